#include "ikb/core/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include "ikb/core/error.hpp"

namespace ikb {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void io_error(const fs::path& file, const std::string& what) {
  throw OutputError(file.string() + ": " + what);
}

}  // namespace

void write_file_atomic(const fs::path& file, const std::string& content) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) io_error(file, "cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      io_error(file, "write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    io_error(file, "cannot rename into place: " + ec.message());
  }
}

}  // namespace ikb

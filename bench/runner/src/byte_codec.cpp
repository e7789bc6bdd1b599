#include "ikb/runner/byte_codec.hpp"

#include <cstring>

#include "ikb/core/error.hpp"

namespace ikb {

void ByteWriter::text(const std::string& v) {
  value(static_cast<std::uint64_t>(v.size()));
  out_ += v;
}

std::string ByteReader::text() {
  const auto n = value<std::uint64_t>();
  if (n > remaining()) cut_short();
  std::string v = bytes_.substr(at_, n);
  at_ += n;
  return v;
}

void ByteReader::raw(void* p, std::size_t n) {
  if (n > remaining()) cut_short();
  if (n) std::memcpy(p, bytes_.data() + at_, n);
  at_ += n;
}

void ByteReader::cut_short() const { throw InputError(what_ + " is cut short (internal)"); }

}  // namespace ikb

#pragma once
// Bytes from a worker process to its parent (isolation.hpp: a case's summary, check-solver's rows):
// values in the machine's own layout, bit for bit, and texts as a 64-bit length and the bytes.
// Both ends are the same binary, so this is no file format: nothing is versioned or portable.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ikb {

class ByteWriter {
 public:
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void value(const T& v) {
    raw(&v, sizeof v);
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void values(std::span<const T> v) {  // the count, then the elements
    value(static_cast<std::uint64_t>(v.size()));
    raw(v.data(), sizeof(T) * v.size());
  }
  void text(const std::string& v);
  void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// Reads what a ByteWriter wrote, in the same order; a read past the end throws InputError
// "<what> is cut short (internal)".
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  template <class T>
    requires std::is_trivially_copyable_v<T>
  T value() {
    T v;
    raw(&v, sizeof v);
    return v;
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  std::vector<T> values() {
    const auto n = value<std::uint64_t>();
    if (n > remaining() / sizeof(T)) cut_short();
    std::vector<T> v(n);
    raw(v.data(), sizeof(T) * v.size());
    return v;
  }
  std::string text();
  void raw(void* p, std::size_t n);
  std::size_t remaining() const { return bytes_.size() - at_; }
  bool done() const { return at_ == bytes_.size(); }

 private:
  [[noreturn]] void cut_short() const;
  const std::string& bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

}  // namespace ikb

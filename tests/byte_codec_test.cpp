// ByteWriter / ByteReader (ikb/runner/byte_codec.hpp) and the worker-to-parent summary on them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "ikb/core/error.hpp"
#include "ikb/runner/byte_codec.hpp"
#include "ikb/runner/isolation.hpp"

namespace ikb {
namespace {

TEST(ByteCodec, ReadsBackWhatWasWrittenInOrder) {
  ByteWriter w;
  w.value(static_cast<char>(3));
  w.text("");
  w.text(std::string("a\0b", 3));
  w.value(-0.0);
  const std::vector<double> v = {1.5, std::numeric_limits<double>::quiet_NaN(), 1e-300};
  w.values(std::span<const double>(v));
  const std::string bytes = w.take();

  ByteReader r(bytes, "test bytes");
  EXPECT_EQ(r.value<char>(), 3);
  EXPECT_EQ(r.text(), "");
  EXPECT_EQ(r.text(), std::string("a\0b", 3));
  const double z = r.value<double>();
  EXPECT_TRUE(z == 0.0 && std::signbit(z));
  const std::vector<double> back = r.values<double>();
  ASSERT_EQ(back.size(), v.size());
  EXPECT_EQ(std::memcmp(back.data(), v.data(), sizeof(double) * v.size()), 0);  // bit for bit
  EXPECT_TRUE(r.done());
}

TEST(ByteCodec, EveryCutShortInputThrowsNamingWhatItReads) {
  ByteWriter w;
  w.text("solver");
  const std::vector<double> v = {1, 2, 3};
  w.values(std::span<const double>(v));
  const std::string bytes = w.take();
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string cut = bytes.substr(0, n);
    ByteReader r(cut, "test bytes");
    try {
      r.text();
      r.values<double>();
      ADD_FAILURE() << "no error at " << n << " of " << bytes.size() << " bytes";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "test bytes is cut short (internal)");
    }
  }
}

TEST(ByteCodec, SummaryRoundTripsExactly) {
  Summary s;
  s.solver = "qp-exact", s.scenario = "figure8", s.trajectory = "figure_eight";
  s.k = 0.4, s.period_s = 7.853981633974483, s.dt = 1e-3, s.duration = 10;
  s.status = "diverged", s.diverged_reason = "at t = 1 s";
  s.status_counts[0] = 9999, s.status_counts[kStatusCount - 1] = 1;
  s.values = {0.1, std::numeric_limits<double>::infinity(), -2.5e-17};
  const Summary back = decode_summary(encode_summary(s));
  EXPECT_EQ(back.solver, s.solver);
  EXPECT_EQ(back.scenario, s.scenario);
  EXPECT_EQ(back.trajectory, s.trajectory);
  EXPECT_EQ(back.status, s.status);
  EXPECT_EQ(back.diverged_reason, s.diverged_reason);
  EXPECT_EQ(back.k, s.k);
  EXPECT_EQ(back.period_s, s.period_s);
  EXPECT_EQ(back.dt, s.dt);
  EXPECT_EQ(back.duration, s.duration);
  EXPECT_EQ(back.status_counts, s.status_counts);
  EXPECT_EQ(back.values, s.values);
  EXPECT_THROW(decode_summary(encode_summary(s).substr(0, 20)), InputError);
}

}  // namespace
}  // namespace ikb

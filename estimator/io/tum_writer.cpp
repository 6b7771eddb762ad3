#include "estimator/io/tum_writer.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace gf {
namespace {

// The number formats of writeTum: t with 9 decimals, the rest shortest round-trip.
void put(std::ostream& os, double v, bool fixed9) {
  std::array<char, 64> buf{};
  const auto r = fixed9 ? std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 9)
                        : std::to_chars(buf.data(), buf.data() + buf.size(), v);
  os.write(buf.data(), r.ptr - buf.data());
}

}  // namespace

TumWriter::TumWriter(const std::string& path) : out_(path) {
  out_.stream() << "# t tx ty tz qx qy qz qw  (s, m, unit quaternion of R_w_b)\n";
}

void TumWriter::add(const StampedPose& sp) {
  if (!std::isfinite(sp.t) || !sp.T.p.allFinite() || !sp.T.q.coeffs().allFinite())
    throw std::runtime_error(out_.path() + ": pose " + std::to_string(n_) + " is not finite");
  std::ostream& os = out_.stream();
  const double v[8] = {sp.t, sp.T.p.x(), sp.T.p.y(), sp.T.p.z(),
                       sp.T.q.x(), sp.T.q.y(), sp.T.q.z(), sp.T.q.w()};
  for (int i = 0; i < 8; ++i) {
    if (i > 0) os << ' ';
    put(os, v[i], i == 0);
  }
  os << '\n';
  ++n_;
}

}  // namespace gf

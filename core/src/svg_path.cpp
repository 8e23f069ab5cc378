// SVG path data (SVG 1.1 section 8.3) parsed and flattened into polylines. Curves are
// transformed first (Béziers are affine-invariant) and subdivided uniformly with a segment
// count from the second-derivative bound, so the error bound holds in millimetres. Arcs are
// sampled in their own parameter space with the angular step the tolerance allows at the
// transformed radius.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>

#include "svg_geometry.hpp"

namespace burin::core::svg {

namespace {

constexpr int kMaxPiecesPerSegment = 10000;         // bounds work on absurd inputs
constexpr std::size_t kMaxPointsPerPath = 2000000;  // 32 MB of points

class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}
  void skip() {
    while (i_ < s_.size() &&
           (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == ','))
      ++i_;
  }
  bool done() {
    skip();
    return i_ >= s_.size();
  }
  bool at_number() {
    skip();
    if (i_ >= s_.size()) return false;
    const char ch = s_[i_];
    return std::isdigit(static_cast<unsigned char>(ch)) || ch == '-' || ch == '+' || ch == '.';
  }
  char command() { return s_[i_++]; }
  double number() {
    skip();
    // SVG numbers: sign, digits, optional fraction, optional exponent; "1.5.5" is 1.5 then .5.
    std::size_t j = i_;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    const std::size_t digits_start = j;
    while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
    }
    if (j == digits_start || (j == digits_start + 1 && s_[digits_start] == '.'))
      throw SvgSyntaxError("expected a number at offset " + std::to_string(i_) + " of \"" +
                           excerpt() + "\"");
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
        while (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) ++k;
        j = k;
      }
    }
    const std::size_t start = s_[i_] == '+' ? i_ + 1 : i_;
    double v = 0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + j, v);
    if (r.ec != std::errc() || !std::isfinite(v))
      throw SvgSyntaxError("number out of range at offset " + std::to_string(i_) + " of \"" +
                           excerpt() + "\"");
    i_ = j;
    return v;
  }
  bool flag() {  // arc flags are one character and need no separator: "a1 1 0 01 1 1"
    skip();
    if (i_ < s_.size() && (s_[i_] == '0' || s_[i_] == '1')) return s_[i_++] == '1';
    throw SvgSyntaxError("expected an arc flag 0 or 1 at offset " + std::to_string(i_) + " of \"" +
                         excerpt() + "\"");
  }
  std::string excerpt() const {
    return std::string(s_.substr(0, 60)) + (s_.size() > 60 ? "..." : "");
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

int pieces(double bound_numerator, double tolerance) {
  // Uniform subdivision into n pieces errs by at most bound_numerator / n^2.
  const double n = std::ceil(std::sqrt(std::max(0.0, bound_numerator) / tolerance));
  return int(std::clamp(n, 1.0, double(kMaxPiecesPerSegment)));
}

class Flattener {
 public:
  Flattener(const Affine& m, double tolerance) : m_(m), tol_(tolerance) {}

  void move_to(Vec2 p) {
    end_subpath();
    add(m_.apply(p));
  }
  void line_to(Vec2 p) { add(m_.apply(p)); }
  void cubic(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3) {
    const Vec2 a = m_.apply(p0), b = m_.apply(p1), c = m_.apply(p2), d = m_.apply(p3);
    // |B''| <= 6 max(|a - 2b + c|, |b - 2c + d|); uniform error <= |B''|max / (8 n^2).
    const double m2 = std::max(length(a - b * 2 + c), length(b - c * 2 + d));
    const int n = pieces(0.75 * m2, tol_);
    for (int i = 1; i <= n; ++i) {
      const double t = double(i) / n, u = 1 - t;
      add(a * (u * u * u) + b * (3 * u * u * t) + c * (3 * u * t * t) + d * (t * t * t));
    }
  }
  void quadratic(Vec2 p0, Vec2 p1, Vec2 p2) {
    const Vec2 a = m_.apply(p0), b = m_.apply(p1), c = m_.apply(p2);
    const int n = pieces(0.25 * length(a - b * 2 + c), tol_);
    for (int i = 1; i <= n; ++i) {
      const double t = double(i) / n, u = 1 - t;
      add(a * (u * u) + b * (2 * u * t) + c * (t * t));
    }
  }
  // Elliptical arc, endpoint parameterization (SVG 1.1 F.6.5, radii corrected per F.6.6).
  void arc(Vec2 p0, double rx, double ry, double phi_deg, bool large, bool sweep, Vec2 p1) {
    rx = std::fabs(rx);
    ry = std::fabs(ry);
    if (p0 == p1) return;
    if (rx == 0 || ry == 0) return line_to(p1);
    const double phi = phi_deg * std::numbers::pi / 180, cs = std::cos(phi), sn = std::sin(phi);
    const double dx = (p0.x - p1.x) / 2, dy = (p0.y - p1.y) / 2;
    const double x1 = cs * dx + sn * dy, y1 = -sn * dx + cs * dy;
    const double lambda = x1 * x1 / (rx * rx) + y1 * y1 / (ry * ry);
    if (lambda > 1) {
      rx *= std::sqrt(lambda);
      ry *= std::sqrt(lambda);
    }
    const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double k = std::sqrt(std::max(0.0, num / den));
    if (large == sweep) k = -k;
    const double cxp = k * rx * y1 / ry, cyp = -k * ry * x1 / rx;
    const Vec2 centre{cs * cxp - sn * cyp + (p0.x + p1.x) / 2,
                      sn * cxp + cs * cyp + (p0.y + p1.y) / 2};
    const double theta1 = std::atan2((y1 - cyp) / ry, (x1 - cxp) / rx);
    double delta = std::atan2((-y1 - cyp) / ry, (-x1 - cxp) / rx) - theta1;
    if (sweep && delta < 0) delta += 2 * std::numbers::pi;
    if (!sweep && delta > 0) delta -= 2 * std::numbers::pi;
    // Chord sagitta R (1 - cos(dθ/2)) <= tolerance at the largest transformed radius R.
    const double r_mm = m_.max_scale() * std::max(rx, ry);
    const double max_step = r_mm > tol_ ? 2 * std::acos(1 - tol_ / r_mm) : std::numbers::pi / 2;
    const int n =
        int(std::clamp(std::ceil(std::fabs(delta) / max_step), 1.0, double(kMaxPiecesPerSegment)));
    for (int i = 1; i < n; ++i) {
      const double t = theta1 + delta * i / n;
      const double ex = rx * std::cos(t), ey = ry * std::sin(t);
      line_to({centre.x + cs * ex - sn * ey, centre.y + sn * ex + cs * ey});
    }
    line_to(p1);  // exactly the endpoint, so subpaths close without a gap
  }
  void close() {
    current_.closed = true;
    Vec2 start = current_.points.empty() ? Vec2{} : current_.points.front();
    end_subpath();
    current_.points.push_back(start);  // a following command continues from the start point
  }
  std::vector<Subpath> finish() {
    end_subpath();
    return std::move(out_);
  }

 private:
  void add(Vec2 p) {
    if (++total_ > kMaxPointsPerPath)
      throw SvgSyntaxError("path flattens to more than " + std::to_string(kMaxPointsPerPath) +
                           " points; simplify it or use a coarser tolerance");
    current_.points.push_back(p);
  }
  void end_subpath() {
    if (current_.points.size() > 1) out_.push_back(std::move(current_));
    current_ = {};
  }
  Affine m_;
  double tol_;
  Subpath current_;
  std::size_t total_ = 0;
  std::vector<Subpath> out_;
};

}  // namespace

std::vector<double> parse_number_list(std::string_view text) {
  Scanner s(text);
  std::vector<double> out;
  while (!s.done()) {
    if (!s.at_number()) throw SvgSyntaxError("expected a number in \"" + s.excerpt() + "\"");
    out.push_back(s.number());
  }
  return out;
}

std::vector<Subpath> flatten_path(std::string_view d, const Affine& to_mm, double tolerance) {
  Scanner s(d);
  Flattener f(to_mm, tolerance);
  Vec2 cur{}, start{}, last_ctrl{};
  char last = 0;  // previous command (upper case), for S/T reflection
  char cmd = 0;
  while (!s.done()) {
    if (!s.at_number()) {
      cmd = s.command();
      if (!std::strchr("MmLlHhVvCcSsQqTtAaZz", cmd))
        throw SvgSyntaxError(std::string("unknown path command '") + cmd + "' in \"" + s.excerpt() +
                             "\"");
    } else if (cmd == 0 || cmd == 'Z' || cmd == 'z') {
      throw SvgSyntaxError("path data must start with a command: \"" + s.excerpt() + "\"");
    }
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const char up = char(std::toupper(static_cast<unsigned char>(cmd)));
    auto pt = [&] {
      const double x = s.number(), y = s.number();
      return rel ? Vec2{cur.x + x, cur.y + y} : Vec2{x, y};
    };
    Vec2 ctrl = cur;  // reflection base for the next S/T
    switch (up) {
      case 'M':
        cur = start = pt();
        f.move_to(cur);
        cmd = rel ? 'l' : 'L';  // further pairs are implicit line-tos
        break;
      case 'L':
        cur = pt();
        f.line_to(cur);
        break;
      case 'H':
        cur.x = rel ? cur.x + s.number() : s.number();
        f.line_to(cur);
        break;
      case 'V':
        cur.y = rel ? cur.y + s.number() : s.number();
        f.line_to(cur);
        break;
      case 'C':
      case 'S': {
        const Vec2 c1 = up == 'C' ? pt() : (last == 'C' || last == 'S' ? cur * 2 - last_ctrl : cur);
        const Vec2 c2 = pt(), p = pt();
        f.cubic(cur, c1, c2, p);
        ctrl = c2;
        cur = p;
        break;
      }
      case 'Q':
      case 'T': {
        const Vec2 c1 = up == 'Q' ? pt() : (last == 'Q' || last == 'T' ? cur * 2 - last_ctrl : cur);
        const Vec2 p = pt();
        f.quadratic(cur, c1, p);
        ctrl = c1;
        cur = p;
        break;
      }
      case 'A': {
        const double rx = s.number(), ry = s.number(), phi = s.number();
        const bool large = s.flag(), sweep = s.flag();
        const Vec2 p = pt();
        f.arc(cur, rx, ry, phi, large, sweep, p);
        cur = p;
        break;
      }
      case 'Z':
        f.close();
        cur = start;
        break;
    }
    last_ctrl = ctrl;
    last = up;
    if (up == 'Z') cmd = 'Z';
  }
  return f.finish();
}

}  // namespace burin::core::svg

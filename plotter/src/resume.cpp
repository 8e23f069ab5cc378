#include "burin/plotter/resume.hpp"

#include <cctype>

namespace burin::plotter {

namespace {

// The modal words a G-code line sets, as text (number spelling kept as written).
struct Modal {
  std::string motion;  // "G0" / "G1", empty until seen
  std::string feed, x, y, z;
};

void scan(const std::string& line, Modal& m) {
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(line[i])));
    if (c == ';') return;  // comment to end of line
    if (c == '(') {
      const std::size_t close = line.find(')', i);
      if (close == std::string::npos) return;
      i = close + 1;
      continue;
    }
    if (!std::isalpha(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < n && line[j] == ' ') ++j;
    const std::size_t start = j;
    while (j < n && (std::isdigit(static_cast<unsigned char>(line[j])) || line[j] == '.' ||
                     line[j] == '-' || line[j] == '+'))
      ++j;
    const std::string value = line.substr(start, j - start);
    if (c == 'G' && (value == "0" || value == "00")) m.motion = "G0";
    if (c == 'G' && (value == "1" || value == "01")) m.motion = "G1";
    if (c == 'F') m.feed = value;
    if (c == 'X') m.x = value;
    if (c == 'Y') m.y = value;
    if (c == 'Z') m.z = value;
    i = j;
  }
}

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

std::vector<std::string> grbl_resume_preamble(const std::vector<StreamLine>& lines,
                                              std::size_t first, const std::string& pen_up,
                                              const std::string& pen_up_dwell) {
  Modal m;
  for (std::size_t i = 0; i < first && i < lines.size(); ++i) scan(lines[i].text, m);
  std::vector<std::string> out = {"G21", "G90", pen_up};
  if (!pen_up_dwell.empty()) out.push_back(pen_up_dwell);
  // The pen-up line may itself be a Z move: the XY move comes after it, pen already up.
  std::string xy;
  if (!m.x.empty()) xy += " X" + m.x;
  if (!m.y.empty()) xy += " Y" + m.y;
  if (!xy.empty()) out.push_back("G0" + xy);
  if (!m.feed.empty()) out.push_back("G1 F" + m.feed);
  if (m.motion == "G0" || (m.motion.empty() && !m.feed.empty())) out.push_back("G0");
  if (m.motion == "G1" && m.feed.empty()) out.push_back("G1");
  return out;
}

std::vector<std::string> hpgl_resume_preamble(const std::vector<StreamLine>& lines,
                                              std::size_t first) {
  std::string pen, velocity;
  for (std::size_t i = 0; i < first && i < lines.size(); ++i) {
    // One line may hold several instructions ("PU;SP0;").
    const std::string& t = lines[i].text;
    for (std::size_t p = 0; p < t.size();) {
      const std::size_t end = t.find(';', p);
      const std::string ins = t.substr(p, end == std::string::npos ? std::string::npos : end - p);
      if (starts_with(ins, "SP")) pen = ins + ";";
      if (starts_with(ins, "VS")) velocity = ins + ";";
      if (end == std::string::npos) break;
      p = end + 1;
    }
  }
  std::vector<std::string> out = {"IN;"};
  if (!pen.empty()) out.push_back(pen);
  if (!velocity.empty()) out.push_back(velocity);
  out.push_back("PU;");
  return out;
}

}  // namespace burin::plotter

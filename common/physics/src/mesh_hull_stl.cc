// STL reading and writing for MeshHull (declared in mesh_hull.h).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>

#include "crewsim/physics/mesh_hull.h"
#include "crewsim/util/check.h"

namespace crewsim::physics {
namespace {

struct Token {
  std::string text;
  int line;
};

// Recursive-descent reader of the ASCII STL grammar:
//   solid [name] { facet normal n n n outer loop vertex x y z (x3) endloop endfacet } endsolid
class AsciiStlReader {
 public:
  AsciiStlReader(const std::string& path, const std::string& text) : path_(path) {
    std::istringstream lines(text);
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n) {
      std::istringstream words(line);
      for (std::string w; words >> w;) tokens_.push_back({w, n});
    }
  }

  std::vector<Triangle> Read() {
    Expect("solid");
    const int solid_line = tokens_[pos_ - 1].line;
    while (pos_ < tokens_.size() && tokens_[pos_].line == solid_line) ++pos_;  // the name
    std::vector<Triangle> tris;
    for (;;) {
      const std::string& w = Next("'facet' or 'endsolid'");
      if (w == "endsolid") break;
      if (w != "facet") Fail("expected 'facet' or 'endsolid', got '" + w + "'");
      Expect("normal");
      for (int k = 0; k < 3; ++k) Number("normal");
      Expect("outer");
      Expect("loop");
      Triangle t;
      for (Vector3& v : t) {
        Expect("vertex");
        v.x() = Number("vertex");
        v.y() = Number("vertex");
        v.z() = Number("vertex");
      }
      Expect("endloop");
      Expect("endfacet");
      tris.push_back(t);
    }
    return tris;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    const int line = pos_ == 0 ? 1 : tokens_[pos_ - 1].line;
    throw Error(util::StrCat("STL file ", path_, ":", line, ": ", what));
  }
  const std::string& Next(const char* expected) {
    if (pos_ >= tokens_.size()) {
      Fail(util::StrCat("unexpected end of file, expected ", expected));
    }
    return tokens_[pos_++].text;
  }
  void Expect(const char* word) {
    const std::string& w = Next(util::StrCat("'", word, "'").c_str());
    if (w != word) Fail(util::StrCat("expected '", word, "', got '", w, "'"));
  }
  double Number(const char* after) {
    const std::string& w = Next("a number");
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size() || !std::isfinite(x)) {
      Fail(util::StrCat("expected a number after '", after, "', got '", w, "'"));
    }
    return x;
  }

  std::string path_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

std::vector<Triangle> ReadBinary(const std::string& bytes, std::uint32_t count) {
  std::vector<Triangle> tris(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(i) + 12;  // skip normal
    for (std::size_t k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 * k, sizeof xyz);  // little-endian IEEE floats
      tris[i][k] = Vector3(xyz[0], xyz[1], xyz[2]);
    }
  }
  return tris;
}

}  // namespace

MeshHull MeshHull::LoadStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  CREWSIM_THROW_UNLESS(in.good(), "cannot open STL file ", path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Binary when the size matches 84 + 50 n (an ASCII file may not start with "solid").
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(count)) {
      return MeshHull(ReadBinary(bytes, count), path);
    }
  }
  const auto first = bytes.find_first_not_of(" \t\r\n");
  CREWSIM_THROW_UNLESS(first != std::string::npos && bytes.compare(first, 5, "solid") == 0,
                       "STL file ", path, ": neither ASCII (does not start with 'solid') nor ",
                       "binary (size ", bytes.size(), " is not 84 + 50 x triangle count)");
  return MeshHull(AsciiStlReader(path, bytes).Read(), path);
}

void WriteAsciiStl(const std::string& path, const std::vector<Triangle>& triangles,
                   const std::string& solid_name) {
  std::ofstream out(path);
  CREWSIM_THROW_UNLESS(out.good(), "cannot write STL file ", path);
  out << std::setprecision(17) << "solid " << solid_name << "\n";
  for (const Triangle& t : triangles) {
    Vector3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    if (n.norm() > 0.0) n.normalize();
    out << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
    for (const Vector3& v : t) out << "      vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << solid_name << "\n";
  CREWSIM_THROW_UNLESS(out.good(), "error while writing STL file ", path);
}

}  // namespace crewsim::physics

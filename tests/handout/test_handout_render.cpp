// The rendered handout: PDF text and pixels (poppler-utils), SVG, TikZ and HTML content.
#include "handout_fixtures.hpp"
#include "report/handout_cairo.hpp"
#include "report/handout_html.hpp"
#include "report/handout_tikz.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace rotproof;
using namespace rotproof::handout;

namespace {

std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

// A scratch directory removed at the end of the test case.
struct scratch {
  std::filesystem::path dir;
  scratch() {
    dir = std::filesystem::temp_directory_path() / ("rotproof-handout-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
  }
  ~scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
};

// Runs a command and returns its standard output; the exit status must be 0. The tools come
// from poppler-utils, which ./run installs: a missing tool fails the test, it never skips.
std::string run(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = ::pclose(pipe);
  INFO(command << " printed: " << out.substr(0, 400));
  REQUIRE(status == 0);
  return out;
}

// Lines with runs of blanks squeezed to one space, trimmed.
std::vector<std::string> squeezed_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string word, out;
    while (words >> word) out += (out.empty() ? "" : " ") + word;
    if (!out.empty()) lines.push_back(out);
  }
  return lines;
}

bool has_line_ending_with(const std::vector<std::string>& lines, const std::string& tail) {
  for (const std::string& line : lines)
    if (line.size() >= tail.size() && line.compare(line.size() - tail.size(), tail.size(), tail) == 0) return true;
  return false;
}

struct grey_image {
  int width = 0, height = 0;
  std::string pixels;
  int at(int x, int y) const { return static_cast<unsigned char>(pixels[static_cast<std::size_t>(y * width + x)]); }
};

// A binary PGM (P5, maxval 255) as pdftoppm -gray writes it.
grey_image read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int maxval = 0;
  grey_image image;
  in >> magic >> image.width >> image.height >> maxval;
  in.get();
  REQUIRE(magic == "P5");
  REQUIRE(maxval == 255);
  image.pixels.assign(static_cast<std::size_t>(image.width * image.height), '\0');
  in.read(&image.pixels[0], static_cast<std::streamsize>(image.pixels.size()));
  REQUIRE(in.gcount() == static_cast<std::streamsize>(image.pixels.size()));
  return image;
}

}  // namespace

TEST_CASE("PDF: byte-reproducible, fixed dates, one page per layout page", "[handout][pdf]") {
  const std::string a = handout_to_pdf(test::hab_handout());
  const std::string b = handout_to_pdf(test::hab_handout());
  REQUIRE(a.rfind("%PDF-", 0) == 0);
  CHECK((a == b));  // parenthesised: on failure Catch would print the whole file
  CHECK(a.find("/CreationDate (20000101000000Z)") != std::string::npos);
  CHECK(a.find("/ModDate (20000101000000Z)") != std::string::npos);
  CHECK(occurrences(a, "/Type /Page\n") + occurrences(a, "/Type /Page ") >= 3);
  scratch tmp;
  const std::string pdf = tmp.write("handout.pdf", a);
  const std::string info = run("pdfinfo " + pdf);
  const std::size_t pages = info.find("Pages:");
  REQUIRE(pages != std::string::npos);
  CHECK(std::stoi(info.substr(pages + 6)) == 3);
  CHECK(info.find("595.276 x 841.89 pts (A4)") != std::string::npos);
}

TEST_CASE("PDF text: pdftotext finds every cell's angles, matrix and encodings inside its cell", "[handout][pdf]") {
  const handout_content& content = test::hab_handout();
  const page_layout layout = layout_pages(content);
  scratch tmp;
  const std::string pdf = tmp.write("handout.pdf", handout_to_pdf(content));

  const std::string first = run("pdftotext -f 1 -l 1 " + pdf + " -");
  CHECK(first.find("Euler angles: heading-attitude-bank") != std::string::npos);
  CHECK(first.find("R = Ry(heading) Rz(attitude) Rx(bank) =") != std::string::npos);
  for (const char* entry : {"ch*ca", "-ch*sa*cb + sh*sb", "ch*sa*sb + sh*cb", "ca*cb", "-ca*sb", "-sh*sa*sb + ch*cb"})
    CHECK(first.find(entry) != std::string::npos);
  CHECK(first.find("Singular cases (gimbal lock)") != std::string::npos);

  std::size_t cells_checked = 0;
  for (std::size_t p = 1; p < layout.pages.size(); ++p) {
    const page& pg = layout.pages[p];
    for (std::size_t i = 0; i < pg.cells.size(); ++i) {
      const rect& box = pg.cells[i];
      const cell& c = content.cells[static_cast<std::size_t>(pg.cell_indices[i] - 1)];
      // Crop to the cell (at 72 dpi a pixel is a point): the text must lie inside its own cell.
      const std::string text = run("pdftotext -layout -r 72 -f " + std::to_string(p + 1) + " -l " + std::to_string(p + 1) +
                                   " -x " + std::to_string(static_cast<int>(box.x)) + " -y " +
                                   std::to_string(static_cast<int>(box.y)) + " -W " +
                                   std::to_string(static_cast<int>(box.w)) + " -H " +
                                   std::to_string(static_cast<int>(box.h)) + " " + pdf + " -");
      const std::vector<std::string> lines = squeezed_lines(text);
      INFO("cell " << c.index << ":\n" << text);
      // The title as drawn, with the double space pdftotext squeezes.
      CHECK(has_line_ending_with(lines, std::to_string(c.index) + " " + c.title.substr(c.title.find("  ") + 2)));
      for (const auto& row : c.matrix) CHECK(has_line_ending_with(lines, row[0] + " " + row[1] + " " + row[2]));
      CHECK(has_line_ending_with(lines, c.quaternion));
      CHECK(has_line_ending_with(lines, c.axis_angle));
      CHECK((text.find("SINGULAR") != std::string::npos) == c.singular);
      ++cells_checked;
    }
  }
  CHECK(cells_checked == 24);
}

TEST_CASE("PDF pixels: pages are drawn, cells have ink, gutters between cells stay blank", "[handout][pdf]") {
  const handout_content& content = test::hab_handout();
  const page_layout layout = layout_pages(content);
  scratch tmp;
  const std::string pdf = tmp.write("handout.pdf", handout_to_pdf(content));
  const int dpi = 36;  // 0.5 pixel per point
  const double px = dpi / 72.0;
  run("pdftoppm -gray -r " + std::to_string(dpi) + " " + pdf + " " + (tmp.dir / "page").string());
  for (std::size_t p = 0; p < layout.pages.size(); ++p) {
    const grey_image image = read_pgm((tmp.dir / ("page-" + std::to_string(p + 1) + ".pgm")).string());
    INFO("page " << p + 1);
    CHECK(image.width == static_cast<int>(page_width * px + 0.5));
    std::size_t dark = 0;
    for (const char v : image.pixels) dark += static_cast<unsigned char>(v) < 128 ? 1 : 0;
    CHECK(dark > image.pixels.size() / 100);  // not blank: at least 1% ink
    const page& pg = layout.pages[p];
    for (std::size_t i = 0; i < pg.cells.size(); ++i) {
      const rect& box = pg.cells[i];
      // Ink inside the cell (away from its border): the aeroplane and the texts.
      std::size_t ink = 0;
      for (int y = static_cast<int>((box.y + 3) * px); y < static_cast<int>((box.bottom() - 3) * px); ++y)
        for (int x = static_cast<int>((box.x + 3) * px); x < static_cast<int>((box.right() - 3) * px); ++x)
          ink += image.at(x, y) < 128 ? 1 : 0;
      CHECK(ink > 150);
      // The strip right of the cell up to its neighbour (or the margin) holds no ink at all:
      // nothing of this cell spills over, nothing of the next one reaches in.
      const int left = static_cast<int>((box.right() + 1.5) * px) + 1;
      const int right = static_cast<int>((box.right() + 6.5) * px);
      for (int y = static_cast<int>(box.y * px); y < static_cast<int>(box.bottom() * px); ++y)
        for (int x = left; x <= right; ++x) {
          INFO("cell " << pg.cell_indices[i] << " gutter pixel " << x << "," << y);
          if (image.at(x, y) < 200) FAIL_CHECK("ink in the gutter");
        }
      const int top = static_cast<int>((box.bottom() + 1.5) * px) + 1;
      const int bottom = static_cast<int>((box.bottom() + 6.5) * px);
      for (int y = top; y <= bottom; ++y)
        for (int x = static_cast<int>(box.x * px); x < static_cast<int>(box.right() * px); ++x)
          if (image.at(x, y) < 200) FAIL_CHECK("ink below cell " << pg.cell_indices[i] << " at " << x << "," << y);
    }
  }
}

TEST_CASE("SVG: one canvas with the pages stacked, byte-reproducible", "[handout][svg]") {
  const std::string a = handout_to_svg(test::hab_handout());
  const std::string b = handout_to_svg(test::hab_handout());
  // cairo numbers its surfaces and glyphs process-wide, so the second drawing gets other ids
  // from cairo: equal bytes show that the ids are renumbered by content (no test names them).
  CHECK((a == b));  // not CHECK(a == b): Catch would print the whole SVG on failure
  CHECK(a.rfind("<?xml", 0) == 0);
  CHECK(a.find("viewBox=\"0 0 595.276 2549.67\"") != std::string::npos);  // 3 pages and 2 rules of 12 pt
  CHECK(a.find("</svg>") != std::string::npos);
}

TEST_CASE("TeX: TikZ draws the same figures, matrices exact", "[handout][tex]") {
  const handout_content& content = test::hab_handout();
  const std::string tex = handout_to_latex(content);
  CHECK(tex.find("\\documentclass") != std::string::npos);
  CHECK(tex.find("\\usepackage{tikz}") != std::string::npos);
  CHECK(occurrences(tex, "\\begin{tikzpicture}") == 24 + 1 + 4 + 2);
  CHECK(occurrences(tex, "\\textbf{SINGULAR}") == 8);
  CHECK(tex.find("$q = (\\frac{\\sqrt{2}}{2}, 0, 0, \\frac{\\sqrt{2}}{2})$") != std::string::npos);
  CHECK(tex.find("- c_{h} s_{a} c_{b}") == std::string::npos);  // signs stay with their terms
  CHECK(tex.find("-c_{h} s_{a} c_{b} + s_{h} s_{b}") != std::string::npos);
  CHECK(tex.find("nan") == std::string::npos);
  // The first cell's nose: the same coordinates as the plain-data figure, y flipped.
  const figure& fig = content.cells[0].picture;
  const segment& nose = fig.segments[0];
  char expected[64];
  std::snprintf(expected, sizeof expected, "(%.2f,%.2f) -- (%.2f,%.2f);", nose.from.x, -nose.from.y, nose.to.x, -nose.to.y);
  CHECK(tex.find(expected) != std::string::npos);
}

TEST_CASE("TeX on a finer grid: axes keep their root, off-lattice angles their arccos", "[handout][tex]") {
  const convention& conv = heading_attitude_bank();
  const orientation_table table = build_orientation_table(conv, 45);
  const std::string tex = handout_to_latex(build_handout(table, conv, test::label_measurer()));
  std::size_t roots = 0;
  std::size_t arccos = 0;
  for (const orientation& o : table.orientations) {
    roots += o.rotation.root == exact(1) ? 0 : 1;
    arccos += o.rotation.angle_known ? 0 : 1;
  }
  REQUIRE(roots > 0);
  REQUIRE(arccos > 0);
  CHECK(occurrences(tex, ")\\sqrt{") == roots);
  CHECK(occurrences(tex, "angle $\\arccos\\left(") == arccos);
}

TEST_CASE("HTML: self-contained, inline SVG, readable without scripts", "[handout][html]") {
  const std::string html = handout_to_html(test::hab_handout());
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(occurrences(html, "<svg ") == 24 + 1 + 4 + 2);
  CHECK(occurrences(html, "class=\"cell singular\"") == 8);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("src=") == std::string::npos);
  CHECK(html.find("href") == std::string::npos);
  CHECK(html.find("url(") == std::string::npos);
  CHECK(html.find("@import") == std::string::npos);
  // The only address is the SVG namespace name, which nothing fetches.
  CHECK(occurrences(html, "http") == occurrences(html, "xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK(html.find("<td>-ch*sa*cb + sh*sb</td>") != std::string::npos);
  CHECK(html.find("6  heading 90, attitude 90, bank 0 &#8212; SINGULAR") != std::string::npos);
}

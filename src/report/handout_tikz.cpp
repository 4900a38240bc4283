/// @file
/// TikZ renderer of the handout: the plain-data figures as tikzpictures, texts as LaTeX.
#include "report/handout_tikz.hpp"

#include "report/table_latex.hpp"


namespace rotproof::handout {
namespace {

std::string coordinate(const point& p, const rect& box) {
  return "(" + two_decimals(p.x - box.x) + "," + two_decimals(box.y - p.y) + ")";
}

std::string colour(const rgb& c) {
  return "{rgb,1:red," + two_decimals(c.r) + ";green," + two_decimals(c.g) + ";blue," + two_decimals(c.b) + "}";
}

std::string stroke_options(const paint& look) {
  std::string out = "draw=" + colour(look.stroke) + ",line width=" + two_decimals(look.width) + "pt";
  if (look.style == dash::dashed) out += ",dash pattern=on 3pt off 2pt";
  if (look.style == dash::dotted) out += ",dash pattern=on 0.01pt off " + two_decimals(2 * look.width) + "pt,line cap=round";
  return out;
}

// Plain handout text in LaTeX: specials escaped, the degree and radical signs as math.
std::string text(const std::string& plain) {
  const std::string escaped = latex_escape(plain);
  std::string out;
  for (std::size_t i = 0; i < escaped.size();) {
    if (escaped.compare(i, 2, "\xC2\xB0") == 0) {
      out += "\\ensuremath{^\\circ}";
      i += 2;
    } else if (escaped.compare(i, 3, "\xE2\x88\x9A") == 0) {
      std::size_t end = i + 3;
      while (end < escaped.size() && escaped[end] >= '0' && escaped[end] <= '9') ++end;
      out += "\\ensuremath{\\sqrt{" + escaped.substr(i + 3, end - i - 3) + "}}";
      i = end;
    } else {
      out += escaped[i++];
    }
  }
  return out;
}

std::string captioned(const captioned_figure& f) {
  return "\\begin{minipage}[t]{" + two_decimals(f.picture.box.w) + "pt}\\centering\n" + figure_to_tikz(f.picture) +
         "\\\\[1pt]\n{\\scriptsize " + text(f.caption) + "\\par}\n\\end{minipage}";
}

}  // namespace

std::string figure_to_tikz(const figure& fig, bool dashed_frame) {
  const rect& box = fig.box;
  std::string out = "\\begin{tikzpicture}[x=1pt,y=1pt,line join=round]\n";
  out += "\\useasboundingbox (0,0) rectangle (" + two_decimals(box.w) + "," + two_decimals(-box.h) + ");\n";
  if (dashed_frame) out += "\\draw[line width=1.2pt,dash pattern=on 4pt off 2pt] (0,0) rectangle (" + two_decimals(box.w) + "," + two_decimals(-box.h) + ");\n";
  for (const polygon& p : fig.polygons) {
    if (p.points.empty()) continue;
    std::string options;
    if (p.look.filled) options += "fill=" + colour(p.look.fill);
    if (p.look.width > 0) options += (options.empty() ? "" : ",") + stroke_options(p.look);
    out += "\\path[" + options + "] ";
    for (const point& q : p.points) out += coordinate(q, box) + " -- ";
    out += "cycle;\n";
  }
  for (const segment& s : fig.segments)
    out += "\\draw[" + stroke_options(s.look) + "] " + coordinate(s.from, box) + " -- " + coordinate(s.to, box) + ";\n";
  // Anchored at the baseline, as cairo and the inline SVG draw it: the same `at` gives the same
  // spot whatever the text's height and depth.
  for (const label& l : fig.labels)
    out += "\\node[anchor=base,inner sep=0pt,font=\\fontsize{" + two_decimals(l.size) + "}{" + two_decimals(l.size * 1.2) +
           "}\\selectfont" + (l.italic ? "\\itshape" : "") + "] at " +
           coordinate({l.at.x, l.at.y + label_baseline_drop * l.size}, box) + " {" + text(l.text) + "};\n";
  out += "\\end{tikzpicture}";
  return out;
}

std::string handout_to_latex(const handout_content& content) {
  const intro_page& intro = content.intro;
  std::string out;
  out += "% rotproof handout: " + content.convention_name + ", step " + std::to_string(content.step) + "\n";
  out += "\\RequirePackage{fix-cm}\n";
  out += "\\documentclass[10pt]{article}\n";
  out += "\\usepackage[a4paper,margin=1.2cm]{geometry}\n";
  out += "\\usepackage{amsmath}\n";
  out += "\\usepackage{tikz}\n";
  out += "\\setlength{\\parindent}{0pt}\n";
  out += "\\begin{document}\n";
  out += "\\section*{" + text(intro.title) + "}\n";
  out += text(intro.subtitle) + "\n\n\\medskip\n";

  out += "\\begin{minipage}[t]{" + two_decimals(intro.body_axes.picture.box.w) + "pt}\\vspace{0pt}\\centering\n" +
         figure_to_tikz(intro.body_axes.picture) + "\\\\\n{\\scriptsize " + text(intro.body_axes.caption) +
         "\\par}\n\\end{minipage}\\hfill\n";
  out += "\\begin{minipage}[t]{0.44\\textwidth}\\vspace{0pt}\n\\textbf{Body axes and parts}\n";
  out += "\\begin{itemize}\\setlength{\\itemsep}{0pt}\\small\n";
  for (const legend_entry& entry : intro.legend) out += "\\item " + text(entry.text) + "\n";
  out += "\\end{itemize}\n{\\footnotesize " + text(intro.projection_note) + "\\par}\n\\end{minipage}\n\n";

  out += "\\subsection*{The three rotations, in this order}\n";
  for (const std::string& step : intro.steps) out += text(step) + "\\\\\n";
  out += "\\smallskip\n\n";
  for (std::size_t k = 0; k < intro.step_figures.size(); ++k)
    out += captioned(intro.step_figures[k]) + (k + 1 < intro.step_figures.size() ? "\\hfill\n" : "\n\n");

  out += "\\subsection*{The matrix}\n\\[ \\text{" + latex_escape(intro.product) + "} = \\begin{pmatrix}";
  for (std::size_t i = 0; i < 3; ++i) {
    if (i > 0) out += " \\\\";
    for (std::size_t j = 0; j < 3; ++j) out += (j == 0 ? " " : " & ") + intro.matrix_latex[i][j];
  }
  out += " \\end{pmatrix} \\]\n" + text(intro.matrix_note) + "\n\n";

  out += "\\subsection*{Singular cases (gimbal lock)}\n";
  out += "\\begin{minipage}[t]{0.46\\textwidth}\\vspace{0pt}\\small " + text(intro.singular_text) +
         "\\end{minipage}\\hfill\n";
  for (const captioned_figure& f : intro.singular_figures) out += "\\begin{minipage}[t]{" + two_decimals(f.picture.box.w + 4) +
                                                                   "pt}\\vspace{0pt}" + captioned(f) + "\\end{minipage}\n";
  out += "\n\\medskip\n{\\small " + text(intro.summary) + "\\par}\n";
  out += "\\newpage\n";

  out += "\\subsection*{" + text(content.convention_name) + ": the " + std::to_string(content.cells.size()) +
         " orientations}\n";
  for (std::size_t n = 0; n < content.cells.size(); ++n) {
    const cell& c = content.cells[n];
    const orientation& o = c.source;
    out += "\\begin{minipage}[t]{0.32\\textwidth}\\centering\n";
    out += figure_to_tikz(c.picture, c.singular) + "\\\\[1pt]\n\\raggedright\\footnotesize\n";
    out += "\\textbf{" + std::to_string(c.index) + "}\\enspace ";
    for (std::size_t k = 0; k < 3; ++k)
      out += (k > 0 ? ", " : "") + latex_escape(content.angle_names[k]) + " $" + std::to_string(c.angles[k]) + "$";
    if (c.singular) out += " \\textbf{SINGULAR}";
    out += "\\\\[2pt]\n$R = \\begin{pmatrix}";
    for (std::size_t i = 0; i < 3; ++i) {
      if (i > 0) out += " \\\\";
      for (std::size_t j = 0; j < 3; ++j) out += (j == 0 ? " " : " & ") + to_latex(o.matrix[i][j]);
    }
    out += " \\end{pmatrix}$\\\\[2pt]\n";
    out += "$q = " + tuple_latex({&o.q.w, &o.q.x, &o.q.y, &o.q.z}) + "$\\\\\n";
    out += "axis $" + axis_latex(o.rotation) + "$, angle $" + angle_latex(o.rotation) + "$\n";
    out += "\\end{minipage}";
    out += (n % 3 == 2 || n + 1 == content.cells.size()) ? "\n\n\\medskip\n" : "\\hfill\n";
  }
  out += "\\end{document}\n";
  return out;
}

}  // namespace rotproof::handout

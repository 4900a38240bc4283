/// @file
/// Theorem group: the 24 quarter-turn orientations are closed under composition and inverse,
/// with conjugacy classes of sizes 1, 3, 6, 6, 8 (identity; face half-turns; face
/// quarter-turns; edge half-turns; vertex third-turns).
#include "proof_support.hpp"

#include "rotproof/group.hpp"

#include <algorithm>
#include <map>

namespace rotproof {

certificate prove_group(const proof_input& in) {
  const orientation_table& t = in.quarter_turns;
  certificate c;
  c.name = "group";
  c.statement = "the 24 distinct orientations of the 90-degree grid form a group (identity, products and inverses "
                "stay among them) whose conjugacy classes have sizes 1, 3, 6, 6, 8: the identity, 3 face "
                "half-turns, 6 face quarter-turns, 6 edge half-turns, 8 vertex third-turns";
  c.method = "compose every pair and invert every element in exact arithmetic, conjugate every element by "
             "every other to form the classes, and classify each class by its axis-angle pair";
  std::vector<exact_matrix> m;
  for (const orientation& o : t.orientations) m.push_back(o.matrix);
  std::string failure;
  const auto fail = [&failure](const std::string& why) {
    if (failure.empty()) failure = why;
  };

  if (m.size() != 24) fail(std::to_string(m.size()) + " orientations, not 24");
  if (std::none_of(m.begin(), m.end(), [](const exact_matrix& x) { return is_identity(x); })) fail("the identity is missing");
  // Every product formed here (not by composition_table, which made the stored table): the
  // stored table must name, for each i and j, the member equal to m[i] * m[j] in this order.
  bool tabulated = !t.composition.empty();
  if (tabulated && (t.composition.size() != m.size() ||
                    std::any_of(t.composition.begin(), t.composition.end(), [&](const auto& r) { return r.size() != m.size(); }))) {
    fail("the tabulated composition table disagrees with the products: it is not " + std::to_string(m.size()) + " by " +
         std::to_string(m.size()));
    tabulated = false;
  }
  int closed = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = 0; j < m.size(); ++j) {
      const exact_matrix p = m[i] * m[j];
      const auto found = std::find(m.begin(), m.end(), p);
      if (found == m.end()) {
        fail("#" + std::to_string(i + 1) + " * #" + std::to_string(j + 1) + " = " + to_string(p) + " is not among them");
        continue;
      }
      ++closed;
      const int k = static_cast<int>(found - m.begin()) + 1;
      if (tabulated && t.composition[i][j] != k)
        fail("the tabulated composition table disagrees with the products: #" + std::to_string(i + 1) + " * #" +
             std::to_string(j + 1) + " is #" + std::to_string(k) + ", the table says #" +
             std::to_string(t.composition[i][j]));
    }
  }
  c.steps.push_back({"products that stay among them", std::to_string(closed) + " of " + std::to_string(m.size() * m.size())});
  int inverses = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const exact_matrix inverse = transpose(m[i]);
    if (std::find(m.begin(), m.end(), inverse) != m.end()) ++inverses;
    else fail("the inverse of #" + std::to_string(i + 1) + ", " + to_string(inverse) + ", is not among them");
  }
  c.steps.push_back({"inverses that stay among them", std::to_string(inverses) + " of " + std::to_string(m.size())});

  if (failure.empty()) {
    // Classes, each classified by its first member; every member must be of the same kind.
    const std::map<std::string, std::size_t> expected{{"identity", 1},       {"face half-turn", 3},
                                                      {"face quarter-turn", 6}, {"edge half-turn", 6},
                                                      {"vertex third-turn", 8}};
    std::string sizes;
    std::map<std::string, std::size_t> found;
    for (const std::vector<int>& cls : conjugacy_classes(m)) {
      const std::string kind = classify(to_axis_angle(m[static_cast<std::size_t>(cls.front())])).class_name;
      std::string members;
      for (const int k : cls) {
        members += (members.empty() ? "#" : ", #") + std::to_string(k + 1);
        const orientation& o = t.orientations[static_cast<std::size_t>(k)];
        if (classify(to_axis_angle(o.matrix)).class_name != kind) fail("class of #" + std::to_string(cls.front() + 1) + " mixes kinds");
        if (!o.class_name.empty() && o.class_name != kind) {
          fail("#" + std::to_string(k + 1) + " is labelled " + o.class_name + " but is a " + kind);
        }
      }
      found[kind] += cls.size();
      sizes += (sizes.empty() ? "" : ", ") + std::to_string(cls.size());
      c.steps.push_back({"class " + kind, std::to_string(cls.size()) + ": " + members});
    }
    c.steps.push_back({"class sizes", sizes});
    if (found != expected) fail("the classes are not 1 identity, 3 face half-turns, 6 face quarter-turns, 6 edge half-turns, 8 vertex third-turns");
  }
  c.outcome = failure.empty() ? verdict::proven : verdict::refuted;
  c.counterexample = failure;
  return c;
}

}  // namespace rotproof

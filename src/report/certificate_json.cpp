/// @file
/// JSON emitter for theorem certificates.
#include "report/certificate_json.hpp"

#include <nlohmann/json.hpp>

namespace rotproof {
namespace {

using json = nlohmann::ordered_json;

// Adds "theorems" and "summary" to document, after whatever members it already has.
void add_certificates(json& document, const std::vector<certificate>& certificates) {
  json theorems = json::array();
  int proven = 0;
  int refuted = 0;
  int undecided = 0;
  for (const certificate& c : certificates) {
    json steps = json::array();
    for (const proof_step& s : c.steps) steps.push_back(json{{"description", s.description}, {"result", s.result}});
    json theorem = json::object();
    theorem["name"] = c.name;
    theorem["statement"] = c.statement;
    theorem["method"] = c.method;
    theorem["steps"] = std::move(steps);
    theorem["verdict"] = to_string(c.outcome);
    // A counterexample on a proven theorem would be meaningless, so its absence is the signal.
    if (c.outcome == verdict::refuted) theorem["counterexample"] = c.counterexample;
    theorems.push_back(std::move(theorem));
    switch (c.outcome) {
      case verdict::proven: ++proven; break;
      case verdict::refuted: ++refuted; break;
      case verdict::undecided: ++undecided; break;
    }
  }
  document["theorems"] = std::move(theorems);
  document["summary"] = json{{"theorems", certificates.size()},
                             {"proven", proven},
                             {"refuted", refuted},
                             {"undecided", undecided}};
}

}  // namespace

std::string certificates_to_json(const std::vector<certificate>& certificates) {
  json document = json::object();
  add_certificates(document, certificates);
  return document.dump(2) + "\n";
}

std::string certificates_to_json_element(const std::vector<certificate>& certificates, const std::string& convention_id) {
  json element = json::object();
  element["convention"] = convention_id;  // first: ordered_json keeps the order of insertion
  add_certificates(element, certificates);
  return element.dump(2);
}

}  // namespace rotproof

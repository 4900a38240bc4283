/// @file
/// Writing a conversion as text or JSON, narrowed by --to.
#include "convert_output.hpp"

#include "exit_codes.hpp"
#include "rotproof/convention.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace rotproof::cli {

using validate::conversion;
using validate::converted_euler;
using validate::converted_value;

bool convert_selection::wants(const converted_euler& e) const {
  if (all_conventions) return true;
  for (const std::string& id : convention_ids)
    if (id == e.conv->id) return true;
  return false;
}

convert_selection parse_selection(const std::string& list) {
  convert_selection s;
  if (list.empty()) return s;
  s = convert_selection{false, false, false, false, false, {}};
  std::string item;
  const auto take = [&](const std::string& name) {
    if (name == "matrix") s.matrix = true;
    else if (name == "quaternion") s.quaternion = true;
    else if (name == "axis-angle") s.axis_angle = true;
    else if (name == "rotvec") s.rotvec = true;
    else if (name == "euler") s.all_conventions = true;
    else if (name.rfind("euler:", 0) == 0) {
      try {
        s.convention_ids.push_back(find_convention(name.substr(6)).id);
      } catch (const std::invalid_argument& e) {
        throw usage_error(std::string("--to ") + name + ": " + e.what());
      }
    } else {
      throw usage_error("--to: unknown part '" + name +
                        "' (known: matrix, quaternion, axis-angle, rotvec, euler, euler:CONVENTION)");
    }
  };
  for (const char ch : list + ",") {
    if (ch != ',') {
      if (ch != ' ') item += ch;  // "quaternion, euler:ZYX" as people type it
      continue;
    }
    if (!item.empty()) take(item);
    item.clear();
  }
  return s;
}

namespace {

// "sqrt(2)/2 (0.70710678118654752)": the exact value, then its decimal unless they are one text.
std::string text_of(const converted_value& v) {
  if (v.exact.empty() || v.exact == v.decimal) return v.exact.empty() ? v.decimal : v.exact;
  return v.exact + " (" + v.decimal + ")";
}

template <std::size_t N>
std::string tuple_text(const std::array<converted_value, N>& values, const std::array<std::size_t, N>& order) {
  std::string out = "(";
  for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + text_of(values[order[i]]);
  return out + ")";
}

std::string label(const converted_euler& e) {
  std::string out = e.conv->id + (e.passive ? ", passive" : "");
  out += " (";
  for (std::size_t i = 0; i < e.conv->aliases.size(); ++i) out += (i ? ", " : "") + e.conv->aliases[i];
  for (std::size_t i = 0; i < e.conv->library_labels.size(); ++i) out += (i ? ", " : "; ") + e.conv->library_labels[i];
  return out + ")";
}

void text_body(std::string& out, const conversion& c, const convert_selection& s, const std::string& indent) {
  const std::string unit = c.radians ? "radians" : "degrees";
  if (s.matrix) {
    out += indent + "matrix (row-major):\n";
    for (std::size_t r = 0; r < 3; ++r)
      out += indent + "  " + tuple_text<3>({c.matrix[3 * r], c.matrix[3 * r + 1], c.matrix[3 * r + 2]}, {0, 1, 2}) + "\n";
  }
  if (s.quaternion) {
    out += indent + "quaternion (w, x, y, z): " + tuple_text<4>(c.quaternion, {0, 1, 2, 3}) + "\n";
    out += indent + "quaternion (x, y, z, w): " + tuple_text<4>(c.quaternion, {1, 2, 3, 0}) +
           "  (scipy as_quat, Eigen coeffs(), three.js)\n";
  }
  if (s.axis_angle)
    out += indent + "axis-angle: axis " + tuple_text<3>(c.axis, {0, 1, 2}) + ", angle " + text_of(c.angle) + " " + unit + "\n";
  if (s.rotvec) out += indent + "rotation vector (" + unit + "): " + tuple_text<3>(c.rotvec, {0, 1, 2}) + "\n";
  bool heading = false;
  for (const converted_euler& e : c.conventions) {
    if (!s.wants(e)) continue;
    if (!heading) out += indent + "Euler angles (" + unit + ", canonical; the names other libraries use in brackets):\n";
    heading = true;
    out += indent + "  " + label(e) + ": " + tuple_text<3>(e.angles, {0, 1, 2});
    if (e.singular) out += "  SINGULAR: " + e.family;
    out += "\n";
  }
}

using json = nlohmann::ordered_json;

json value_json(const converted_value& v) { return v.best(); }
json decimal_json(const converted_value& v) { return v.decimal; }

template <std::size_t N>
json array_json(const std::array<converted_value, N>& values, json (*f)(const converted_value&)) {
  json out = json::array();
  for (const converted_value& v : values) out.push_back(f(v));
  return out;
}

json body_json(const conversion& c, const convert_selection& s) {
  json out = json::object();
  out["angle_unit"] = c.radians ? "radians" : "degrees";
  if (s.matrix) {
    json m = json::array(), d = json::array();
    for (std::size_t r = 0; r < 3; ++r) {
      m.push_back(json::array({value_json(c.matrix[3 * r]), value_json(c.matrix[3 * r + 1]), value_json(c.matrix[3 * r + 2])}));
      d.push_back(json::array({decimal_json(c.matrix[3 * r]), decimal_json(c.matrix[3 * r + 1]), decimal_json(c.matrix[3 * r + 2])}));
    }
    out["matrix"] = m;
    out["matrix_decimal"] = d;
  }
  if (s.quaternion) {
    const auto q = [&](json (*f)(const converted_value&)) {
      return json{{"w", f(c.quaternion[0])}, {"x", f(c.quaternion[1])}, {"y", f(c.quaternion[2])}, {"z", f(c.quaternion[3])}};
    };
    out["quaternion"] = q(value_json);
    out["quaternion_decimal"] = q(decimal_json);
    out["quaternion_scalar_last"] = json::array({value_json(c.quaternion[1]), value_json(c.quaternion[2]),
                                                 value_json(c.quaternion[3]), value_json(c.quaternion[0])});
  }
  if (s.axis_angle) {
    out["axis"] = array_json(c.axis, value_json);
    out["axis_decimal"] = array_json(c.axis, decimal_json);
    out["angle"] = value_json(c.angle);
    out["angle_decimal"] = c.angle.decimal;
  }
  if (s.rotvec) {
    out["rotvec"] = array_json(c.rotvec, value_json);
    out["rotvec_decimal"] = array_json(c.rotvec, decimal_json);
  }
  if (c.input_singular) out["singular"] = *c.input_singular;
  json list = json::array();
  for (const converted_euler& e : c.conventions) {
    if (!s.wants(e)) continue;
    list.push_back(json{{"id", e.conv->id},
                        {"aliases", e.conv->aliases},
                        {"libraries", e.conv->library_labels},
                        {"passive", e.passive},
                        {"angles", array_json(e.angles, value_json)},
                        {"angles_decimal", array_json(e.angles, decimal_json)},
                        {"singular", e.singular},
                        {"family", e.singular ? json(e.family) : json(nullptr)}});
  }
  if (s.all_conventions || !s.convention_ids.empty()) out["conventions"] = list;
  return out;
}

}  // namespace

std::string convert_text(const conversion& c, const convert_selection& s, const std::string& input) {
  std::string out = "input: " + input + "\n";
  for (const std::string& note : c.notes) out += "note: " + note + "\n";
  text_body(out, c, s, "");
  if (c.lattice) {
    out += "exact values of " + c.lattice_description + ", the lattice rotation the input rounds:\n";
    text_body(out, *c.lattice, s, "  ");
  }
  return out;
}

std::string convert_json(const conversion& c, const convert_selection& s, const std::string& input) {
  json out = json::object();
  out["input"] = input;
  out["notes"] = c.notes;
  const json body = body_json(c, s);
  for (auto it = body.begin(); it != body.end(); ++it) out[it.key()] = it.value();
  if (c.lattice) {
    json lattice = body_json(*c.lattice, s);
    lattice["description"] = c.lattice_description;
    out["lattice"] = lattice;
  }
  return out.dump(2) + "\n";
}

}  // namespace rotproof::cli

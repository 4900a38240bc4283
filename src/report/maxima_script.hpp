/// @file
/// A Maxima batch script that re-derives every claim `rotproof prove` certifies, on its own
/// (Maxima's trig simplifier and exact arithmetic, not GiNaC nor rotproof's), one PASS or
/// FAIL line per claim.
#pragma once

#include "rotproof/maxima_input.hpp"

#include <string>
#include <vector>

namespace rotproof {

/// The claim names in script order. Each is its theorem's name, alone or followed by "/" and
/// a detail ("closed-form", "grid/90,0,270", "encodings/07/quaternion", "singularities/07");
/// unique, stable from run to run, without whitespace. Throws std::invalid_argument when the
/// step does not divide 360 or a table's step disagrees with it.
std::vector<std::string> maxima_claim_names(const maxima_input& in);

/// The batch script. `maxima -q -r 'batchload("FILE")$' </dev/null` prints "PASS name" or
/// "FAIL name" for each claim in the order of maxima_claim_names (a claim whose check raises
/// a Maxima error is a FAIL), then "rotproof-maxima: N claims, P passed, F failed". Exact
/// values are written with exact::to_string(), so the script is byte-identical across runs.
std::string maxima_script(const maxima_input& in);

}  // namespace rotproof

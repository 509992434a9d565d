// Helpers for the model-reader tests: a small valid model to mutate, and assertions that reading
// a document (or the model after one edit) fails with an InputError at a given JSON pointer with
// a given reason.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "model/model_reader.h"

namespace femdem::test {

// Three blocks (a base and two stacked ones), one material, a bonded and a dry interface,
// a fixed base, a pressure on a tagged top edge, a static analysis and two control points.
inline nlohmann::json base_model() {
  return nlohmann::json::parse(R"({
    "format": "femdem-model", "version": 1, "title": "test stack", "units": "SI",
    "plane": {"kind": "plane_stress", "thickness": 0.5},
    "gravity": {"vector": [0, -9.81]},
    "materials": [{"name": "stone", "E": 32e9, "nu": 0.15, "rho": 2500}],
    "interfaces": [
      {"name": "mortar", "pn": 2.98e11, "pt": 3e10, "mu": 0.7, "bonded": true,
       "c": 6e6, "ft": 2.1e5, "pf": 1.41e10, "Gf": 8.5},
      {"name": "dry", "pn": 1e10, "pt": 1e9, "mu": 0.6}],
    "joints": {"default": "mortar", "rules": [{"groups": ["foundation", "stack"], "interface": "dry"}]},
    "blocks": [
      {"name": "base", "group": "foundation", "material": "stone",
       "polygon": [[0, 0], [1, 0], [1, 0.2], [0, 0.2]]},
      {"name": "lower", "group": "stack", "material": "stone",
       "polygon": [[0, 0.2], [1, 0.2], [1, 0.7], [0, 0.7]]},
      {"name": "upper", "group": "stack", "material": "stone",
       "polygon": [[0, 0.7], [1, 0.7], [1, 1.2], [0, 1.2]], "edge_tags": {"top": [2]}}],
    "boundary_conditions": [{"type": "fixed", "where": {"y": 0}}],
    "loads": [{"type": "edge", "edges": {"tag": "top"}, "value": 1e5}],
    "analysis": {"type": "static", "load_steps": 5},
    "output": {"control_points": [{"name": "tl", "point": [0, 1.2], "block": "upper"},
                                  {"name": "tr", "point": [1, 1.2]}]}
  })");
}

inline nlohmann::json::json_pointer ptr(const std::string& p) { return nlohmann::json::json_pointer(p); }

// Reads `doc` as "test.json" and checks the error's file, pointer and reason substring.
inline void expect_input_error(const nlohmann::json& doc, const std::string& path, const std::string& reason_part) {
  try {
    (void)read_model_json(doc, "test.json");
    ADD_FAILURE() << "expected an InputError at " << path << " containing '" << reason_part << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.json");
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << "reason: " << e.reason();
    const std::string prefix = path.empty() ? std::string("test.json: ") : "test.json: at " + path + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

// base_model() changed by `edit` (a callable taking nlohmann::json&) must fail to read with an
// InputError at `path` whose reason contains `reason_part`.
template <class Edit>
void expect_edit_rejected(const std::string& path, const std::string& reason_part, const Edit& edit) {
  nlohmann::json d = base_model();
  edit(d);
  expect_input_error(d, path, reason_part);
}

}  // namespace femdem::test

// shard fields [--json]
// The field registry (particles/field_registry.hpp): the particle store's fields and the
// output quantities `[output].fields` accepts, with units, carriers and meanings. `--json` is
// what postprocess/shard_fields.json holds (the Python run loader reads it; a test keeps the
// two equal).
#include <cstdio>
#include <string>
#include <string_view>

#include "commands.hpp"
#include "shard/particles/field_registry.hpp"

namespace shard::app {

namespace {

const char* carrier_name(Carrier c) {
  switch (c) {
    case Carrier::every: return "every";
    case Carrier::strength: return "strength";
    case Carrier::plastic: return "plastic";
    case Carrier::damage: return "damage";
    case Carrier::thermal: return "thermal";
    case Carrier::nonlocal: return "nonlocal";
  }
  return "?";
}

std::string json_string(std::string_view s) {
  std::string o = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    o += ch;
  }
  return o + "\"";
}

void print_json() {
  std::printf("{\n  \"store_fields\": [\n");
  const std::size_t ns = std::size(kStoreFields), no = std::size(kOutputFields);
  for (std::size_t k = 0; k < ns; ++k) {
    const StoreField& f = kStoreFields[k];
    std::printf("    {\"name\": %s, \"unit\": %s, \"carrier\": \"%s\", \"state\": %s, \"halo\": %s, "
                "\"meaning\": %s}%s\n",
                json_string(f.name).c_str(), json_string(f.unit).c_str(), carrier_name(f.carrier),
                f.state ? "true" : "false", f.halo ? "true" : "false", json_string(f.meaning).c_str(),
                k + 1 < ns ? "," : "");
  }
  std::printf("  ],\n  \"output_fields\": [\n");
  for (std::size_t k = 0; k < no; ++k) {
    const OutputField& f = kOutputFields[k];
    std::printf("    {\"name\": %s, \"components\": %d, \"type\": \"%s\", \"unit\": %s, "
                "\"unit_axisymmetric\": %s, \"carrier\": \"%s\", \"default\": %s, \"meaning\": %s}%s\n",
                json_string(f.name).c_str(), f.components,
                f.type == OutputType::int32 ? "int32" : "float64",
                json_string(output_unit(f, Geometry::planar)).c_str(),
                json_string(output_unit(f, Geometry::axisymmetric)).c_str(), carrier_name(f.carrier),
                f.is_default ? "true" : "false", json_string(f.meaning).c_str(), k + 1 < no ? "," : "");
  }
  std::printf("  ]\n}\n");
}

void print_table() {
  std::printf("Output quantities ([output].fields; * = default; \"id\" is always written):\n\n");
  std::printf("  %-18s %4s  %-10s %-9s  %s\n", "name", "comp", "unit", "carried", "meaning");
  for (const OutputField& f : kOutputFields) {
    std::string unit(f.unit);
    if (f.name == "mass") unit = "kg/m | kg";
    std::printf("  %-18s %4d  %-10s %-9s  %s%s\n", std::string(f.name).c_str(), f.components,
                unit.c_str(), carrier_name(f.carrier), f.is_default ? "* " : "",
                std::string(f.meaning).c_str());
  }
  std::printf("\nParticle store (checkpoint datasets under /particles):\n\n");
  std::printf("  %-11s %-7s %-9s %-6s %-5s %s\n", "name", "unit", "carried", "state", "halo", "meaning");
  for (const StoreField& f : kStoreFields)
    std::printf("  %-11s %-7s %-9s %-6s %-5s %s\n", std::string(f.name).c_str(),
                std::string(f.unit).c_str(), carrier_name(f.carrier), f.state ? "yes" : "no",
                f.halo ? "yes" : "no", std::string(f.meaning).c_str());
  std::printf("\ncarried: every = every particle; strength = bodies with a strength model; plastic = "
              "bodies whose strength model yields;\ndamage = brittle (JH-2) bodies. Units SI; mass is "
              "kg/m in planar scenes (per unit depth) and kg (ring) in axisymmetric ones.\n");
}

}  // namespace

int fields_command(const FieldsArgs& a) {
  if (a.json)
    print_json();
  else
    print_table();
  return 0;
}

}  // namespace shard::app

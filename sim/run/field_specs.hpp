#pragma once
// The scenario's field as the field's generators take it: the target line,
// the whole field's terrain and, for a soybean field, its plants; and that
// field in the tiles a field run makes it in.

#include <optional>

#include "sim/field/field_tiles.hpp"
#include "sim/field/plant_field.hpp"
#include "sim/field/target_line.hpp"
#include "sim/field/terrain.hpp"
#include "sim/scenario/scenario.hpp"

namespace rowsim::run {

struct FieldSpecs {
  field::TargetLine line;                       // the target line [m, world]
  field::TerrainSpec terrain;                   // the whole field's terrain
  std::optional<field::PlantFieldSpec> plants;  // none for a groove field
};

// Reads what the scenario's field refers to (a surveyed line, a measured
// terrain, surveyed plants); throws InputError naming the file.
FieldSpecs fieldSpecs(const scenario::Scenario& s);

// The field in 2 m tiles, seeded from the scenario's seed; throws
// std::invalid_argument for a spec the generators refuse.
field::TiledField tiledField(const scenario::Scenario& s, FieldSpecs specs);

}  // namespace rowsim::run

#pragma once

#include <optional>
#include <string>

namespace floorcue {

// Length units of a drawing. Drawing coordinates times metres_per_unit() are map metres; there
// is no offset, so a point keeps its coordinates (docs/cad-import.md, "Coordinates").
enum class CadUnits { kAuto, kMillimetre, kCentimetre, kDecimetre, kMetre, kInch, kFoot };

// "auto", "mm", "cm", "dm", "m", "in", "ft" (also "millimeters", "meters", "inches", "feet"...).
// floorcue::Error lists the accepted names for anything else.
[[nodiscard]] CadUnits cad_units_from_string(const std::string& text);
[[nodiscard]] const char* to_string(CadUnits units);  // the short name
[[nodiscard]] double metres_per_unit(CadUnits units);  // 0 for kAuto

// The unit of a DXF/DWG $INSUNITS code (1 in, 2 ft, 4 mm, 5 cm, 6 m, 14 dm); nullopt for 0
// (unitless) and for codes floorcue does not take (miles, microns, light years...).
[[nodiscard]] std::optional<CadUnits> units_from_insunits(int code);

// What the importer uses, and why.
struct ResolvedUnits {
  CadUnits units = CadUnits::kMetre;
  std::string source;   // "$INSUNITS", "--units" or "$INSUNITS overridden by --units"
  std::string warning;  // "" or why the choice may be wrong
};

// Units from the drawing's $INSUNITS when it names one, else `requested` (the --units option).
// An explicit `requested` unit wins over $INSUNITS (templates often carry a wrong $INSUNITS),
// with a warning when they disagree. floorcue::Error when neither gives a unit (`file` names the
// drawing in the message).
[[nodiscard]] ResolvedUnits resolve_units(std::optional<int> insunits, CadUnits requested,
                                          const std::string& file);

}  // namespace floorcue

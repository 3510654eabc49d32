#include "core/cad/cad_units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

struct UnitName {
  const char* name;
  CadUnits units;
};

constexpr std::array<UnitName, 19> kNames{{
    {"auto", CadUnits::kAuto},         {"mm", CadUnits::kMillimetre},     {"millimeter", CadUnits::kMillimetre},
    {"millimetre", CadUnits::kMillimetre}, {"cm", CadUnits::kCentimetre}, {"centimeter", CadUnits::kCentimetre},
    {"centimetre", CadUnits::kCentimetre}, {"dm", CadUnits::kDecimetre},  {"decimeter", CadUnits::kDecimetre},
    {"decimetre", CadUnits::kDecimetre}, {"m", CadUnits::kMetre},         {"meter", CadUnits::kMetre},
    {"metre", CadUnits::kMetre},       {"in", CadUnits::kInch},           {"inch", CadUnits::kInch},
    {"inches", CadUnits::kInch},       {"ft", CadUnits::kFoot},           {"foot", CadUnits::kFoot},
    {"feet", CadUnits::kFoot},
}};

}  // namespace

CadUnits cad_units_from_string(const std::string& text) {
  std::string key = text;
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
  if (key.size() > 1 && key.back() == 's' && key != "inches") key.pop_back();  // "meters" -> "meter"
  for (const UnitName& n : kNames) {
    if (key == n.name) return n.units;
  }
  throw Error("unknown drawing unit '" + text + "': expected auto, mm, cm, dm, m, in or ft");
}

const char* to_string(CadUnits units) {
  switch (units) {
    case CadUnits::kAuto: return "auto";
    case CadUnits::kMillimetre: return "mm";
    case CadUnits::kCentimetre: return "cm";
    case CadUnits::kDecimetre: return "dm";
    case CadUnits::kMetre: return "m";
    case CadUnits::kInch: return "in";
    case CadUnits::kFoot: return "ft";
  }
  return "auto";
}

double metres_per_unit(CadUnits units) {
  switch (units) {
    case CadUnits::kAuto: return 0.0;
    case CadUnits::kMillimetre: return 0.001;
    case CadUnits::kCentimetre: return 0.01;
    case CadUnits::kDecimetre: return 0.1;
    case CadUnits::kMetre: return 1.0;
    case CadUnits::kInch: return 0.0254;
    case CadUnits::kFoot: return 0.3048;
  }
  return 0.0;
}

std::optional<CadUnits> units_from_insunits(int code) {
  switch (code) {
    case 1: return CadUnits::kInch;
    case 2: return CadUnits::kFoot;
    case 4: return CadUnits::kMillimetre;
    case 5: return CadUnits::kCentimetre;
    case 6: return CadUnits::kMetre;
    case 14: return CadUnits::kDecimetre;
    default: return std::nullopt;
  }
}

ResolvedUnits resolve_units(std::optional<int> insunits, CadUnits requested, const std::string& file) {
  // kAuto: the drawing names no unit floorcue takes. (Not an optional: GCC 12 takes its value
  // for uninitialized here when the file is compiled in a unity batch.)
  const CadUnits drawing =
      insunits ? units_from_insunits(*insunits).value_or(CadUnits::kAuto) : CadUnits::kAuto;
  if (requested != CadUnits::kAuto) {
    ResolvedUnits r{requested, "--units", ""};
    if (drawing != CadUnits::kAuto && drawing != requested) {
      r.source = "$INSUNITS overridden by --units";
      r.warning = std::string("the drawing says its unit is ") + to_string(drawing) + " ($INSUNITS " +
                  std::to_string(*insunits) + "); using " + to_string(requested) + " as asked";
    }
    return r;
  }
  if (drawing != CadUnits::kAuto) return {drawing, "$INSUNITS", ""};
  const std::string why = !insunits ? "it has no $INSUNITS"
                          : *insunits == 0
                              ? "its $INSUNITS is 0 (unitless)"
                              : "its $INSUNITS " + std::to_string(*insunits) + " is not a unit floorcue takes";
  throw Error("cannot tell the drawing's unit: " + why + "; pass --units mm|cm|dm|m|in|ft", {file});
}

}  // namespace floorcue

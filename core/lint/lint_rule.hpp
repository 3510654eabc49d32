#pragma once

#include <span>
#include <string_view>

#include "core/common/diagnostic.hpp"

namespace floorcue {

// One lint rule: a stable id (never reused), a short kebab-case name, the severity it has
// unless the configuration changes it, a one-line summary (the table in docs/lint-rules.md)
// and an explanation (`floorcue lint --explain ID`): what it checks, why it matters for
// localization, and how to fix it.
struct LintRule {
  std::string_view id;    // "FC102"
  std::string_view name;  // "unknown-class"
  Severity severity = Severity::kWarning;
  std::string_view summary;
  std::string_view explanation;
};

// Every rule, sorted by id.
[[nodiscard]] std::span<const LintRule> lint_rules();
// The rule with this id or name (case-insensitive id, exact name); nullptr when unknown.
[[nodiscard]] const LintRule* find_lint_rule(std::string_view id_or_name);

// Rule ids, so that rules and tests name them without typos.
namespace rule {
inline constexpr std::string_view kJsonSyntax = "FC100";
inline constexpr std::string_view kSchema = "FC101";
inline constexpr std::string_view kUnknownClass = "FC102";
inline constexpr std::string_view kUnknownCategory = "FC103";
inline constexpr std::string_view kDuplicateId = "FC104";
inline constexpr std::string_view kDuplicateName = "FC105";
inline constexpr std::string_view kFloorPlanUnreadable = "FC106";
inline constexpr std::string_view kInvertedRect = "FC201";
inline constexpr std::string_view kDegenerateRect = "FC202";
inline constexpr std::string_view kObjectOutsideFloorPlan = "FC203";
inline constexpr std::string_view kObjectInSolid = "FC204";
inline constexpr std::string_view kObjectNeverVisible = "FC205";
inline constexpr std::string_view kObstacleClosesDoor = "FC206";
inline constexpr std::string_view kRoomInvalidRegion = "FC301";
inline constexpr std::string_view kRoomUnnamed = "FC302";
inline constexpr std::string_view kRoomNoCategory = "FC303";
inline constexpr std::string_view kRoomNoFreeSpace = "FC304";
inline constexpr std::string_view kRoomsOverlap = "FC305";
inline constexpr std::string_view kFreeSpaceOutsideRooms = "FC306";
inline constexpr std::string_view kRoomUnreachable = "FC307";
inline constexpr std::string_view kObjectOutsideRooms = "FC308";
inline constexpr std::string_view kObjectInSeveralRooms = "FC309";
inline constexpr std::string_view kObstacleCutsOffRoom = "FC310";
inline constexpr std::string_view kDynamicClassObject = "FC401";
inline constexpr std::string_view kClassNoThreshold = "FC402";
inline constexpr std::string_view kImportFailed = "FC500";
inline constexpr std::string_view kImportMapBlockMismatch = "FC501";
inline constexpr std::string_view kImportUnusedRoomLabel = "FC502";
inline constexpr std::string_view kImportWarning = "FC503";
inline constexpr std::string_view kAmbiguousRooms = "FC601";
inline constexpr std::string_view kSignSameText = "FC701";
inline constexpr std::string_view kRoomWithoutSign = "FC702";
inline constexpr std::string_view kSignNotOnWall = "FC703";
inline constexpr std::string_view kSignUnreadable = "FC704";
inline constexpr std::string_view kSignWithoutText = "FC705";
}  // namespace rule

}  // namespace floorcue

// Compile-time checks that the push-constant structs of luster_shared.h have the layout GLSL's
// std430 push_constant block gives them: 4-byte scalars, no hidden padding, 16-byte multiples,
// and within the 128 bytes every Vulkan device guarantees.
#include "luster_shared.h"

#include <luster/passes.h>

#include <cstddef>

namespace luster::shader {

static_assert(sizeof(LusterPrepareParams) == 128, "LusterPrepareParams: 32 scalars");
static_assert(offsetof(LusterPrepareParams, rayScale) == 112, "LusterPrepareParams layout");
static_assert(offsetof(LusterPrepareParams, qScale) == 16, "LusterPrepareParams layout");
static_assert(offsetof(LusterPrepareParams, outputPerInput) == 60, "LusterPrepareParams layout");
static_assert(offsetof(LusterPrepareParams, invInputWidth) == 64, "LusterPrepareParams layout");
static_assert(offsetof(LusterPrepareParams, fadeScale) == 72, "LusterPrepareParams layout");
static_assert(offsetof(LusterPrepareParams, glossFloor) == 84, "LusterPrepareParams layout");
static_assert(offsetof(LusterPrepareParams, fpDispScale) == 92, "LusterPrepareParams layout");
static_assert(sizeof(LusterWarpParams) == 16, "LusterWarpParams layout");
static_assert(sizeof(LusterTilesParams) == 16, "LusterTilesParams layout");
static_assert(sizeof(LusterReprojectParams) == 48, "LusterReprojectParams layout: 12 scalars");
static_assert(offsetof(LusterReprojectParams, inputOffsetX) == 32, "LusterReprojectParams layout");
static_assert(offsetof(LusterReprojectParams, exposure) == 20, "LusterReprojectParams layout");
static_assert(sizeof(LusterPrepareParams) <= 128 && sizeof(LusterReprojectParams) <= 128,
              "push constants must fit the guaranteed 128 bytes");
static_assert(LUSTER_TILE == 8, "tile size is baked into the tile-range layout");
static_assert(LUSTER_STAT_COUNT >= 5, "statistics counters");
static_assert(LUSTER_DEBUG_PLANES == uint32_t(DebugPlane::Count) && LUSTER_DEBUG_WC == uint32_t(DebugPlane::Wc) &&
                  LUSTER_DEBUG_WE == uint32_t(DebugPlane::We) && LUSTER_DEBUG_WA == uint32_t(DebugPlane::Wa) &&
                  LUSTER_DEBUG_W == uint32_t(DebugPlane::W) && LUSTER_DEBUG_WBAR_L == uint32_t(DebugPlane::WbarLeft) &&
                  LUSTER_DEBUG_WBAR_R == uint32_t(DebugPlane::WbarRight) &&
                  LUSTER_DEBUG_HOLE_L == uint32_t(DebugPlane::HoleLeft) &&
                  LUSTER_DEBUG_HOLE_R == uint32_t(DebugPlane::HoleRight) &&
                  LUSTER_DEBUG_SOURCE_L == uint32_t(DebugPlane::SourceLeft) &&
                  LUSTER_DEBUG_SOURCE_R == uint32_t(DebugPlane::SourceRight) &&
                  LUSTER_DEBUG_WG == uint32_t(DebugPlane::Wg) && LUSTER_DEBUG_WZ == uint32_t(DebugPlane::Wz),
              "DebugPlane is the shader's LUSTER_DEBUG_* order");
// The public limits restate the shader header's: tie them so neither can drift.
static_assert(kMaxConstraints == LUSTER_MAX_CONSTRAINTS, "kMaxConstraints");
static_assert(kMaxShiftPx == LUSTER_MAX_SHIFT_OUTPUT_PX, "kMaxShiftPx");
static_assert(kMaxConstraintStrength == LUSTER_MAX_CONSTRAINT_STRENGTH, "kMaxConstraintStrength");
static_assert(uint32_t(OutputForm::Layers) == LUSTER_FORM_LAYERS &&
                  uint32_t(OutputForm::StereoPair) == LUSTER_FORM_STEREO_PAIR &&
                  uint32_t(OutputForm::SideBySide) == LUSTER_FORM_SIDE_BY_SIDE &&
                  uint32_t(OutputForm::TopBottom) == LUSTER_FORM_TOP_BOTTOM &&
                  uint32_t(OutputForm::Anaglyph) == LUSTER_FORM_ANAGLYPH,
              "OutputForm values are the shader's LUSTER_FORM_*");
static_assert(uint32_t(DibrMode::Fast) == LUSTER_MODE_FAST && uint32_t(DibrMode::Search) == LUSTER_MODE_SEARCH &&
                  uint32_t(DibrMode::Exact) == LUSTER_MODE_EXACT &&
                  uint32_t(DibrMode::CopyFloor) == LUSTER_MODE_COPY_FLOOR,
              "DibrMode values are the shader's LUSTER_MODE_*");

}  // namespace luster::shader

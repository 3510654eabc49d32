#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace floorcue {

// The inner loop of the beam-end model (Eq. 1 and 6): for particles [begin, end), the sum over
// the beams of the cost table at each beam end's cell. One scalar version and, on x86-64, AVX2
// and AVX-512 versions chosen at run time (one binary runs on any x86-64). Every version
// computes each particle's sum with the same float operations in the same order (eight or
// sixteen particles side by side, not a reordered sum over the beams; no fused multiply-add), so
// all give the same bits.
struct BeamEndKernelInput {
  const float* bx = nullptr;  // beam end points in the robot frame, in cells
  const float* by = nullptr;
  size_t beams = 0;
  const double* x_m = nullptr;  // particles
  const double* y_m = nullptr;
  const double* yaw_rad = nullptr;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double cells_per_m = 0.0;
  const float* cost = nullptr;  // width * height cells, rows from the bottom, then "outside"
  unsigned width = 0;
  unsigned height = 0;
};

enum class SimdPath { kScalar, kAvx2, kAvx512 };
[[nodiscard]] const char* to_string(SimdPath path);

// The paths this CPU runs, scalar first.
[[nodiscard]] std::vector<SimdPath> available_simd_paths();
// The path reweighting uses: the widest available, unless FLOORCUE_SIMD=scalar|avx2|avx512
// says otherwise (read once; an unavailable or unknown name falls back to the widest).
[[nodiscard]] SimdPath active_simd_path();

// sums[i - begin] = sum over the beams of the cost at particle i's beam end k.
void beam_end_sums(const BeamEndKernelInput& in, size_t begin, size_t end, float* sums, SimdPath path);

}  // namespace floorcue

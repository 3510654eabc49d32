#include "core/localization/beam_end_kernels.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define FLOORCUE_X86_SIMD 1
#endif

namespace floorcue {

namespace {

// A particle's position and heading as the loop uses them: the cell coordinates plus one, so
// that one truncation gives floor(x) + 1 for x >= -1 and something <= 0 for x < -1.
struct ParticleInCells {
  float c, s, gx, gy;
};

inline ParticleInCells in_cells(const BeamEndKernelInput& in, size_t i) {
  return {static_cast<float>(std::cos(in.yaw_rad[i])), static_cast<float>(std::sin(in.yaw_rad[i])),
          static_cast<float>((in.x_m[i] - in.origin_x_m) * in.cells_per_m + 1.0),
          static_cast<float>((in.y_m[i] - in.origin_y_m) * in.cells_per_m + 1.0)};
}

void sums_scalar(const BeamEndKernelInput& in, size_t begin, size_t end, float* sums) {
  // Locals, so that the stores to `sums` cannot make the compiler reload them per beam.
  const float* const bx = in.bx;
  const float* const by = in.by;
  const float* const cost = in.cost;
  const size_t beams = in.beams;
  const unsigned w = in.width, h = in.height, outside = in.width * in.height;
  for (size_t i = begin; i < end; ++i) {
    const ParticleInCells p = in_cells(in, i);
    float sum = 0.0F;
    for (size_t k = 0; k < beams; ++k) {
      const float fx = (p.gx + p.c * bx[k]) - p.s * by[k];
      const float fy = (p.gy + p.s * bx[k]) + p.c * by[k];
      // Negative indices wrap to huge unsigned values, so one comparison per axis suffices.
      const auto col = static_cast<unsigned>(static_cast<int>(fx) - 1);
      const auto row = static_cast<unsigned>(static_cast<int>(fy) - 1);
      // A mask, not a branch: GCC compiles the conditional to jumps, which mispredict at walls.
      const unsigned inside = 0U - static_cast<unsigned>((col < w) & (row < h));
      sum += cost[((row * w + col) & inside) | (outside & ~inside)];
    }
    sums[i - begin] = sum;
  }
}

#ifdef FLOORCUE_X86_SIMD

// Eight particles side by side. Without FMA in the target, so a * b + c stays two roundings,
// as in the scalar loop.
__attribute__((target("avx2"))) void sums_avx2(const BeamEndKernelInput& in, size_t begin, size_t end,
                                                float* sums) {
  const __m256i width = _mm256_set1_epi32(static_cast<int>(in.width));
  const __m256i height = _mm256_set1_epi32(static_cast<int>(in.height));
  const __m256i outside = _mm256_set1_epi32(static_cast<int>(in.width * in.height));
  const __m256i one = _mm256_set1_epi32(1);
  const __m256i minus_one = _mm256_set1_epi32(-1);
  size_t i = begin;
  for (; i + 8 <= end; i += 8) {
    alignas(32) float c[8], s[8], gx[8], gy[8];
    for (int l = 0; l < 8; ++l) {
      const ParticleInCells p = in_cells(in, i + static_cast<size_t>(l));
      c[l] = p.c, s[l] = p.s, gx[l] = p.gx, gy[l] = p.gy;
    }
    const __m256 vc = _mm256_load_ps(c), vs = _mm256_load_ps(s);
    const __m256 vgx = _mm256_load_ps(gx), vgy = _mm256_load_ps(gy);
    __m256 sum = _mm256_setzero_ps();
    for (size_t k = 0; k < in.beams; ++k) {
      const __m256 bx = _mm256_set1_ps(in.bx[k]), by = _mm256_set1_ps(in.by[k]);
      const __m256 fx = _mm256_sub_ps(_mm256_add_ps(vgx, _mm256_mul_ps(vc, bx)), _mm256_mul_ps(vs, by));
      const __m256 fy = _mm256_add_ps(_mm256_add_ps(vgy, _mm256_mul_ps(vs, bx)), _mm256_mul_ps(vc, by));
      const __m256i col = _mm256_sub_epi32(_mm256_cvttps_epi32(fx), one);
      const __m256i row = _mm256_sub_epi32(_mm256_cvttps_epi32(fy), one);
      // 0 <= col < width and 0 <= row < height, as the scalar loop's unsigned compare.
      const __m256i inside = _mm256_and_si256(
          _mm256_and_si256(_mm256_cmpgt_epi32(col, minus_one), _mm256_cmpgt_epi32(width, col)),
          _mm256_and_si256(_mm256_cmpgt_epi32(row, minus_one), _mm256_cmpgt_epi32(height, row)));
      const __m256i idx =
          _mm256_blendv_epi8(outside, _mm256_add_epi32(_mm256_mullo_epi32(row, width), col), inside);
      sum = _mm256_add_ps(sum, _mm256_i32gather_ps(in.cost, idx, 4));
    }
    _mm256_storeu_ps(sums + (i - begin), sum);
  }
  if (i < end) sums_scalar(in, i, end, sums + (i - begin));
}

// Sixteen particles side by side, with mask registers for the bounds. (GCC 12 warns about the
// deliberately undefined registers inside its own AVX-512 intrinsics.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
__attribute__((target("avx512f"))) void sums_avx512(const BeamEndKernelInput& in, size_t begin, size_t end,
                                                    float* sums) {
  const __m512i width = _mm512_set1_epi32(static_cast<int>(in.width));
  const __m512i height = _mm512_set1_epi32(static_cast<int>(in.height));
  const __m512i outside = _mm512_set1_epi32(static_cast<int>(in.width * in.height));
  const __m512i one = _mm512_set1_epi32(1);
  size_t i = begin;
  for (; i + 16 <= end; i += 16) {
    alignas(64) float c[16], s[16], gx[16], gy[16];
    for (int l = 0; l < 16; ++l) {
      const ParticleInCells p = in_cells(in, i + static_cast<size_t>(l));
      c[l] = p.c, s[l] = p.s, gx[l] = p.gx, gy[l] = p.gy;
    }
    const __m512 vc = _mm512_load_ps(c), vs = _mm512_load_ps(s);
    const __m512 vgx = _mm512_load_ps(gx), vgy = _mm512_load_ps(gy);
    __m512 sum = _mm512_setzero_ps();
    for (size_t k = 0; k < in.beams; ++k) {
      const __m512 bx = _mm512_set1_ps(in.bx[k]), by = _mm512_set1_ps(in.by[k]);
      const __m512 fx = _mm512_sub_ps(_mm512_add_ps(vgx, _mm512_mul_ps(vc, bx)), _mm512_mul_ps(vs, by));
      const __m512 fy = _mm512_add_ps(_mm512_add_ps(vgy, _mm512_mul_ps(vs, bx)), _mm512_mul_ps(vc, by));
      const __m512i col = _mm512_sub_epi32(_mm512_cvttps_epi32(fx), one);
      const __m512i row = _mm512_sub_epi32(_mm512_cvttps_epi32(fy), one);
      const __mmask16 inside = _mm512_cmplt_epu32_mask(col, width) & _mm512_cmplt_epu32_mask(row, height);
      const __m512i idx = _mm512_mask_add_epi32(outside, inside, _mm512_mullo_epi32(row, width), col);
      sum = _mm512_add_ps(sum, _mm512_i32gather_ps(idx, in.cost, 4));
    }
    _mm512_storeu_ps(sums + (i - begin), sum);
  }
  if (i < end) sums_avx2(in, i, end, sums + (i - begin));
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#endif

}  // namespace

const char* to_string(SimdPath path) {
  switch (path) {
    case SimdPath::kScalar:
      return "scalar";
    case SimdPath::kAvx2:
      return "avx2";
    case SimdPath::kAvx512:
      return "avx512";
  }
  return "?";
}

std::vector<SimdPath> available_simd_paths() {
  std::vector<SimdPath> paths{SimdPath::kScalar};
#ifdef FLOORCUE_X86_SIMD
  if (__builtin_cpu_supports("avx2")) paths.push_back(SimdPath::kAvx2);
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f")) paths.push_back(SimdPath::kAvx512);
#endif
  return paths;
}

SimdPath active_simd_path() {
  static const SimdPath path = [] {
    const std::vector<SimdPath> paths = available_simd_paths();
    if (const char* want = std::getenv("FLOORCUE_SIMD")) {
      for (SimdPath p : paths) {
        if (std::strcmp(want, to_string(p)) == 0) return p;
      }
    }
    return paths.back();
  }();
  return path;
}

void beam_end_sums(const BeamEndKernelInput& in, size_t begin, size_t end, float* sums, SimdPath path) {
  switch (path) {
#ifdef FLOORCUE_X86_SIMD
    case SimdPath::kAvx512:
      sums_avx512(in, begin, end, sums);
      return;
    case SimdPath::kAvx2:
      sums_avx2(in, begin, end, sums);
      return;
#endif
    default:
      sums_scalar(in, begin, end, sums);
      return;
  }
}

}  // namespace floorcue

#include "contact/pair_forces.hpp"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <cstring>

namespace hf {

namespace {

using lanes::Lanes4;
using lanes::V3;

constexpr std::uint32_t kPrefetchPairs = 16;

std::atomic<bool> g_force_scalar{false};

// For each 4-bit touching mask, the offsets of its set bits, left-packed.
alignas(16) const __m128i kPackTouching[16] = {
    _mm_setr_epi32(0, 0, 0, 0), _mm_setr_epi32(0, 0, 0, 0), _mm_setr_epi32(1, 0, 0, 0), _mm_setr_epi32(0, 1, 0, 0),
    _mm_setr_epi32(2, 0, 0, 0), _mm_setr_epi32(0, 2, 0, 0), _mm_setr_epi32(1, 2, 0, 0), _mm_setr_epi32(0, 1, 2, 0),
    _mm_setr_epi32(3, 0, 0, 0), _mm_setr_epi32(0, 3, 0, 0), _mm_setr_epi32(1, 3, 0, 0), _mm_setr_epi32(0, 1, 3, 0),
    _mm_setr_epi32(2, 3, 0, 0), _mm_setr_epi32(0, 2, 3, 0), _mm_setr_epi32(1, 2, 3, 0), _mm_setr_epi32(0, 1, 2, 3)};

template <class T>
struct PairInputs {
  V3<T> xi, xj, vi, vj, wi, wj;
  T ri, rj, dashpot;
};

// The contact of one pair (or of four, lane by lane) from the two grains' state:
// its force on i and the torque per unit lever arm, -(n x F_t), on each grain.
template <class T>
[[gnu::always_inline]] inline void pair_contact(const ContactLaw& law, double dt, const PairInputs<T>& in,
                                                V3<T>& shear, V3<T>& force, V3<T>& torque_per_arm) {
  const V3<T> d = in.xi - in.xj;
  const T dist = lanes::sqrt(dot(d, d));
  const V3<T> n = (1.0 / dist) * d;
  const V3<T> v_rel = contact_relative_velocity<T>(in.vi, in.wi, in.ri, in.vj, in.wj, in.rj, n);
  const ContactForceLanes<T> f = contact_law<T>(law, n, (in.ri + in.rj) - dist, v_rel, in.dashpot, dt, shear);
  force = f.force;
  torque_per_arm = cross(f.tangential, n);
}

[[gnu::always_inline]] inline void add_to_sums(ForceSums& s, const V3<double>& f, double r,
                                               const V3<double>& torque_per_arm) {
  s.f[0] += f.x;
  s.f[1] += f.y;
  s.f[2] += f.z;
  s.f[3] += 1.0;
  s.t[0] += r * torque_per_arm.x;
  s.t[1] += r * torque_per_arm.y;
  s.t[2] += r * torque_per_arm.z;
}

// One contact's result into its grains' sums, in pair order whichever way it was
// computed. j's force is -f: adding it rounds exactly as subtracting f would.
[[gnu::always_inline]] inline void add_contact(const PairForceArrays& a, std::uint32_t p, const V3<double>& f,
                                               const V3<double>& torque_per_arm) {
  const auto [i, j] = a.pair[p];
  add_to_sums(a.sums[i], f, a.xr[i].r, torque_per_arm);
  const V3<double> f_j{-f.x, -f.y, -f.z};
  const std::uint32_t e = a.crossing_slot[p];
  if (e != PairContacts::kNotCrossing) {
    a.crossing_sums[e] = {{f_j.x, f_j.y, f_j.z, 1.0}, {torque_per_arm.x, torque_per_arm.y, torque_per_arm.z, a.stamp}};
  } else {
    add_to_sums(a.sums[j], f_j, a.xr[j].r, torque_per_arm);
  }
}

void law_one_at_a_time(const ContactLaw& law, double dt, const PairForceArrays& a, const std::uint32_t* list,
                       std::uint32_t m) {
  for (std::uint32_t k = 0; k < m; ++k) {
    const std::uint32_t p = list[k];
    const auto [i, j] = a.pair[p];
    const PairInputs<double> in{to_lanes(a.xr[i].x), to_lanes(a.xr[j].x), to_lanes(a.v[i]), to_lanes(a.v[j]),
                                to_lanes(a.w[i]),    to_lanes(a.w[j]),    a.xr[i].r,         a.xr[j].r,
                                a.dashpot[p]};
    V3<double> shear = to_lanes(a.shear[p]), force, torque_per_arm;
    pair_contact(law, dt, in, shear, force, torque_per_arm);
    a.shear[p] = from_lanes(shear);
    add_contact(a, p, force, torque_per_arm);
  }
}

// Four rows (x, y, z, w) into lanes x, y, z and w; transpose_to_rows undoes it.
[[gnu::always_inline, gnu::target("avx2")]] inline void rows_to_lanes(__m256d r0, __m256d r1, __m256d r2, __m256d r3,
                                                                      V3<Lanes4>& x, Lanes4& w) {
  const __m256d xz01 = _mm256_unpacklo_pd(r0, r1), yw01 = _mm256_unpackhi_pd(r0, r1);
  const __m256d xz23 = _mm256_unpacklo_pd(r2, r3), yw23 = _mm256_unpackhi_pd(r2, r3);
  x.x = _mm256_permute2f128_pd(xz01, xz23, 0x20);
  x.z = _mm256_permute2f128_pd(xz01, xz23, 0x31);
  x.y = _mm256_permute2f128_pd(yw01, yw23, 0x20);
  w = _mm256_permute2f128_pd(yw01, yw23, 0x31);
}

// Four (x, y, z, r) records into lanes x, y, z and r.
[[gnu::always_inline, gnu::target("avx2")]] inline void transpose_records(const PositionRadius* const rec[4],
                                                                          V3<Lanes4>& x, Lanes4& r) {
  rows_to_lanes(_mm256_load_pd(rec[0]->x.data()), _mm256_load_pd(rec[1]->x.data()), _mm256_load_pd(rec[2]->x.data()),
                _mm256_load_pd(rec[3]->x.data()), x, r);
}

// Four 3-vectors into lanes x, y, z; the masked load reads no byte past each vector.
[[gnu::always_inline, gnu::target("avx2")]] inline V3<Lanes4> gather(const Vec3* a, const std::uint32_t g[4]) {
  const __m256i xyz = _mm256_setr_epi64x(-1, -1, -1, 0);
  V3<Lanes4> x;
  Lanes4 unused;
  rows_to_lanes(_mm256_maskload_pd(a[g[0]].data(), xyz), _mm256_maskload_pd(a[g[1]].data(), xyz),
                _mm256_maskload_pd(a[g[2]].data(), xyz), _mm256_maskload_pd(a[g[3]].data(), xyz), x, unused);
  return x;
}

// Lanes x, y, z and a fourth lane into four rows (x, y, z, w), one per contact.
[[gnu::always_inline, gnu::target("avx2")]] inline void transpose_to_rows(const V3<Lanes4>& a, __m256d w,
                                                                          __m256d row[4]) {
  const __m256d xy02 = _mm256_unpacklo_pd(a.x, a.y), xy13 = _mm256_unpackhi_pd(a.x, a.y);
  const __m256d zw02 = _mm256_unpacklo_pd(a.z, w), zw13 = _mm256_unpackhi_pd(a.z, w);
  row[0] = _mm256_permute2f128_pd(xy02, zw02, 0x20);
  row[1] = _mm256_permute2f128_pd(xy13, zw13, 0x20);
  row[2] = _mm256_permute2f128_pd(xy02, zw02, 0x31);
  row[3] = _mm256_permute2f128_pd(xy13, zw13, 0x31);
}

[[gnu::always_inline, gnu::target("avx2")]] inline void add_row_to(double* sum, __m256d row) {
  _mm256_store_pd(sum, _mm256_add_pd(_mm256_load_pd(sum), row));
}

// add_contact for one contact of a four-lane group, from its rows: the force
// with a count of 1 (f_row) and the torque per unit lever arm (t_row, last lane 0).
[[gnu::always_inline, gnu::target("avx2")]] inline void add_contact_rows(const PairForceArrays& a, std::uint32_t p,
                                                                         std::uint32_t i, std::uint32_t j,
                                                                         __m256d f_row, __m256d t_row) {
  add_row_to(a.sums[i].f, f_row);
  add_row_to(a.sums[i].t, _mm256_mul_pd(_mm256_broadcast_sd(&a.xr[i].r), t_row));
  const __m256d f_j = _mm256_xor_pd(f_row, _mm256_setr_pd(-0.0, -0.0, -0.0, 0.0));  // -f, count 1
  const std::uint32_t e = a.crossing_slot[p];
  if (e != PairContacts::kNotCrossing) {
    _mm256_store_pd(a.crossing_sums[e].f, f_j);
    _mm256_store_pd(a.crossing_sums[e].t, _mm256_blend_pd(t_row, _mm256_set1_pd(a.stamp), 0b1000));
  } else {
    add_row_to(a.sums[j].f, f_j);
    add_row_to(a.sums[j].t, _mm256_mul_pd(_mm256_broadcast_sd(&a.xr[j].r), t_row));
  }
}

// The law on four contacts at once: one contact's chain of dependent square
// roots and divisions is long, and four independent ones in one register keep
// the units busy. The last group repeats its last contact in the unused lanes
// and keeps only the used ones.
[[gnu::target("avx2")]] void law_four_at_a_time(const ContactLaw& law, double dt, const PairForceArrays& a,
                                                const std::uint32_t* list, std::uint32_t m) {
  for (std::uint32_t k = 0; k < m; k += 4) {
    const std::uint32_t used = std::min<std::uint32_t>(4, m - k);
    std::uint32_t p[4], i[4], j[4];
    for (std::uint32_t l = 0; l < 4; ++l) {
      p[l] = list[k + std::min(l, used - 1)];
      i[l] = a.pair[p[l]].i;
      j[l] = a.pair[p[l]].j;
    }
    const PositionRadius* const rec_i[4] = {&a.xr[i[0]], &a.xr[i[1]], &a.xr[i[2]], &a.xr[i[3]]};
    const PositionRadius* const rec_j[4] = {&a.xr[j[0]], &a.xr[j[1]], &a.xr[j[2]], &a.xr[j[3]]};
    PairInputs<Lanes4> in;
    transpose_records(rec_i, in.xi, in.ri);
    transpose_records(rec_j, in.xj, in.rj);
    in.vi = gather(a.v, i);
    in.vj = gather(a.v, j);
    in.wi = gather(a.w, i);
    in.wj = gather(a.w, j);
    in.dashpot = Lanes4{a.dashpot[p[0]], a.dashpot[p[1]], a.dashpot[p[2]], a.dashpot[p[3]]};
    V3<Lanes4> shear = gather(a.shear, p), force, torque_per_arm;
    pair_contact(law, dt, in, shear, force, torque_per_arm);
    __m256d f_rows[4], t_rows[4], shear_rows[4];
    transpose_to_rows(force, _mm256_set1_pd(1.0), f_rows);
    transpose_to_rows(torque_per_arm, _mm256_setzero_pd(), t_rows);
    transpose_to_rows(shear, _mm256_setzero_pd(), shear_rows);
#pragma GCC unroll 4
    for (std::uint32_t l = 0; l < used; ++l) {
      double* s = a.shear[p[l]].data();
      _mm_storeu_pd(s, _mm256_castpd256_pd128(shear_rows[l]));
      _mm_store_sd(s + 2, _mm256_extractf128_pd(shear_rows[l], 1));
      add_contact_rows(a, p[l], i[l], j[l], f_rows[l], t_rows[l]);
    }
  }
}

// Whether a pair touches; the four-lane search does the same operations.
[[gnu::always_inline]] inline bool pair_touches(const PositionRadius& a, const PositionRadius& b) {
  const double rsum = a.r + b.r;
  const V3<double> d = to_lanes(a.x) - to_lanes(b.x);
  const double dist2 = dot(d, d);
  return dist2 < rsum * rsum && dist2 != 0.0;
}

// Lists pair p if it touches; a contact that has just ended releases its spring.
[[gnu::always_inline]] inline void note_pair(const PairForceArrays& a, std::uint32_t p, bool touches,
                                             std::uint32_t* list, std::uint32_t& m) {
  list[m] = p;
  m += touches;
  // `&`, not `&&`: whether a pair touches is a coin toss, kept out of this rarely taken branch.
  if (!touches & (a.spring_live[p] != 0)) a.shear[p].setZero();
  a.spring_live[p] = touches;
}

std::uint32_t find_touching_one_at_a_time(const PairForceArrays& a, std::uint32_t p_begin, std::uint32_t p_end,
                                          std::uint32_t* list) {
  std::uint32_t m = 0;
  for (std::uint32_t p = p_begin; p < p_end; ++p) {
    if (p + kPrefetchPairs < p_end) __builtin_prefetch(&a.xr[a.pair[p + kPrefetchPairs].j]);
    note_pair(a, p, pair_touches(a.xr[a.pair[p].i], a.xr[a.pair[p].j]), list, m);
  }
  return m;
}

[[gnu::target("avx2")]] std::uint32_t find_touching_four_at_a_time(const PairForceArrays& a, std::uint32_t p_begin,
                                                                  std::uint32_t p_end, std::uint32_t* list) {
  std::uint32_t m = 0, p = p_begin;
  for (; p + 4 <= p_end; p += 4) {
    if (p + kPrefetchPairs + 4 <= p_end)
      for (std::uint32_t l = 0; l < 4; ++l) __builtin_prefetch(&a.xr[a.pair[p + kPrefetchPairs + l].j]);
    const PositionRadius* const rec_i[4] = {&a.xr[a.pair[p].i], &a.xr[a.pair[p + 1].i], &a.xr[a.pair[p + 2].i],
                                            &a.xr[a.pair[p + 3].i]};
    const PositionRadius* const rec_j[4] = {&a.xr[a.pair[p].j], &a.xr[a.pair[p + 1].j], &a.xr[a.pair[p + 2].j],
                                            &a.xr[a.pair[p + 3].j]};
    V3<Lanes4> xi, xj;
    Lanes4 ri, rj;
    transpose_records(rec_i, xi, ri);
    transpose_records(rec_j, xj, rj);
    const V3<Lanes4> d = xi - xj;
    const Lanes4 dist2 = dot(d, d), rsum = ri + rj;
    const int touches = _mm256_movemask_pd(reinterpret_cast<__m256d>((dist2 < rsum * rsum) & (dist2 != 0.0)));
    // The touching ones of p..p+3 packed to the list's end: m never passes p - p_begin,
    // so the four-wide store stays within the block's part of the list.
    _mm_storeu_si128(reinterpret_cast<__m128i*>(list + m),
                     _mm_add_epi32(_mm_set1_epi32(static_cast<int>(p)), kPackTouching[touches]));
    m += __builtin_popcount(touches);
    // Springs are released four pairs at a time: one (rarely taken) branch per four.
    std::uint32_t live;
    std::memcpy(&live, a.spring_live + p, 4);
    const std::uint32_t touching_bytes = (static_cast<std::uint32_t>(touches) * 0x00204081u) & 0x01010101u;
    if (live & ~touching_bytes) [[unlikely]]
      for (std::uint32_t l = 0; l < 4; ++l)
        if (!((touches >> l) & 1) && a.spring_live[p + l]) a.shear[p + l].setZero();
    std::memcpy(a.spring_live + p, &touching_bytes, 4);
  }
  for (; p < p_end; ++p) note_pair(a, p, pair_touches(a.xr[a.pair[p].i], a.xr[a.pair[p].j]), list, m);
  return m;
}

}  // namespace

bool pair_forces_lanes4_available() {
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  return has_avx2;
}

bool pair_forces_use_lanes4() {
  return pair_forces_lanes4_available() && !g_force_scalar.load(std::memory_order_relaxed);
}

void set_pair_forces_scalar(bool force_scalar) { g_force_scalar.store(force_scalar, std::memory_order_relaxed); }

std::size_t add_block_pair_forces(const ContactLaw& law, double dt, const PairForceArrays& a, std::uint32_t p_begin,
                                  std::uint32_t p_end) {
  // First the block's touching pairs (whether a pair within the skin touches
  // is a coin toss, better kept out of the law's loop), then the law on them.
  std::uint32_t* list = a.touching_list + p_begin;
  const bool four = pair_forces_use_lanes4();
  const std::uint32_t m = four ? find_touching_four_at_a_time(a, p_begin, p_end, list)
                               : find_touching_one_at_a_time(a, p_begin, p_end, list);
  if (four)
    law_four_at_a_time(law, dt, a, list, m);
  else
    law_one_at_a_time(law, dt, a, list, m);
  return m;
}

}  // namespace hf

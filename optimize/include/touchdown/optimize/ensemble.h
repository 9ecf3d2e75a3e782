#pragma once
/// Ensemble draws, portable across compilers and standard libraries: std::mt19937_64 (whose
/// output sequence the C++ standard fixes) and our own transforms, no std:: distributions.
///   u      = ((r >> 12) + 0.5) * 2^-52        in [2^-53, 1 - 2^-53], r one 64-bit output
///   uniform [a, b]            a + (b - a) u
///   normal {mean, std}        mean + std * Phi^-1(u') (Boost.Math quantile); with truncate
///                             [lo, hi], u' = Phi(lo') + u (Phi(hi') - Phi(lo')), else u' = u
///   lognormal {median, sigma} median * exp(sigma * Phi^-1(u')) (truncate on the value)
///   values [v0, v1, ...]      member m takes v_m (no random number used)
/// Member m, draw j takes the (m * J + j)-th output of one generator seeded with `seed`
/// (J = number of `vary` entries), so adding members keeps the earlier members' draws.
#include <cstdint>
#include <random>
#include <vector>

#include "touchdown/optimize/study.h"

namespace touchdown::optimize {

/// settings[m] = the draws of member m as settings (path, value text), members in order.
std::vector<std::vector<Setting>> DrawEnsemble(const EnsembleSpec& ensemble);

/// One value of `d` for the uniform number u in (0, 1) (member index for kValues).
double Transform(const Distribution& d, double u, int member);

/// u in (0, 1) from one output of the generator (see above).
double UnitFromBits(std::uint64_t r);

/// Uniform integer in [0, n) from one output: r % n (bias below n / 2^64).
inline std::uint64_t IndexFromBits(std::uint64_t r, std::uint64_t n) { return r % n; }

}  // namespace touchdown::optimize

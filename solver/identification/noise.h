// Seeded noise models for synthetic measurements (errata E10: the paper and the authors' code
// disagree, so both are available).
//
//   gaussian_std  (paper, Section 3.2: "a random noise level of 5% is applied to the standard
//                 deviation"): d_ex_i = d_i + sigma z_i, z_i ~ N(0,1), sigma = fraction * std(d),
//                 std with the n-1 denominator (MATLAB's std). Our reading of the sentence.
//   uniform_rms   (authors' code): d_ex_i = d_i + (0.5 - u_i) * fraction * rms(d), u_i ~ U(0,1),
//                 i.e. uniform in +-fraction/2 * rms(d) (+-2.5 % for fraction 0.05);
//                 rms(d) = sqrt(mean d_i^2) (MATLAB's rms).
// fraction = 0.05 in both published cases. The noise of a datum then has standard deviation
// sigma (gaussian) or fraction * rms / sqrt(12) (uniform); noise_sigma() returns it, and the
// refinement weights residuals by it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace femdem::identification {

enum class NoiseKind { None, GaussianStd, UniformRms };
const char* to_string(NoiseKind k);

struct NoiseModel {
  NoiseKind kind = NoiseKind::None;
  double fraction = 0.05;
  std::uint64_t seed = 0;
};

double sample_std(const std::vector<double>& d);  // n-1 denominator; 0 for fewer than 2 values
double rms(const std::vector<double>& d);

// Standard deviation of the noise each datum receives (0 for None).
double noise_sigma(const NoiseModel& m, const std::vector<double>& clean);

// clean + noise, drawn with Random(m.seed) in index order.
std::vector<double> add_noise(const std::vector<double>& clean, const NoiseModel& m);

}  // namespace femdem::identification

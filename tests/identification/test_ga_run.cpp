// run_ga: MATLAB-ga semantics of the options, stopping rules, failures, determinism.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "identification/benchmark_functions.h"
#include "identification/genetic_algorithm.h"
#include "identification/history_csv.h"

namespace femdem::identification {
namespace {

Bounds box(int n, double lo, double hi) { return Bounds{std::vector<double>(n, lo), std::vector<double>(n, hi)}; }

// GA options of a small single-threaded test run (the other options keep MATLAB's defaults).
GaOptions test_options(std::vector<int> population_sizes, int max_generations, std::uint64_t seed) {
  GaOptions o;
  o.population_sizes = std::move(population_sizes);
  o.max_generations = max_generations;
  o.seed = seed;
  o.threads = 1;
  return o;
}

// The gene values of generation 0 and the population of generation 1 of one GA run on the
// sphere (run twice, with max_generations 0 and 1: the same seed draws the same generation 0).
struct FirstGeneration {
  std::set<double> initial_genes;
  std::vector<std::vector<double>> population;
};
FirstGeneration first_generation(GaOptions o, const Bounds& b) {
  o.max_generations = 0;
  const GaResult initial = run_ga(make_objective(sphere), b, o);
  o.max_generations = 1;
  FirstGeneration g;
  for (const auto& x : initial.final_population) g.initial_genes.insert(x.begin(), x.end());
  g.population = run_ga(make_objective(sphere), b, o).final_population;
  return g;
}

TEST(GaOptions, MatlabDefaults) {
  const GaOptions o3 = resolve_ga_options(GaOptions{}, 3);
  EXPECT_EQ(o3.population_sizes, std::vector<int>{50});  // 50 for n_vars <= 5
  EXPECT_EQ(o3.max_generations, 300);                     // 100 * n_vars
  EXPECT_EQ(o3.max_stall_generations, 50);
  EXPECT_DOUBLE_EQ(o3.function_tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(o3.crossover_fraction, 0.8);
  EXPECT_EQ(resolve_ga_options(GaOptions{}, 6).population_sizes, std::vector<int>{200});
  GaOptions bad;
  bad.crossover_fraction = 1.5;
  EXPECT_THROW(resolve_ga_options(bad, 2), std::invalid_argument);
}

TEST(Ga, EliteKeepsTheBestValueMonotoneAndIsNotReevaluated) {
  const GaOptions o = test_options({20}, 30, 11);  // default elite: ceil(0.05 * 20) = 1
  const GaResult r = run_ga(make_objective(rastrigin), box(3, -5.12, 5.12), o);
  ASSERT_EQ(r.history.size(), 31u);
  EXPECT_EQ(r.history[0].evaluations, 20);
  for (std::size_t g = 1; g < r.history.size(); ++g) {
    EXPECT_LE(r.history[g].best_fitness, r.history[g - 1].best_fitness);
    // At most N - 1 new evaluations per generation: the elite comes from the cache.
    EXPECT_LE(r.history[g].evaluations - r.history[g - 1].evaluations, 19);
  }
  EXPECT_EQ(r.best_fitness, r.history.back().best_fitness);
  EXPECT_EQ(r.best_fitness, rastrigin(r.best_x));
}

TEST(Ga, CrossoverFractionOneNeverCreatesNewGeneValues) {
  // Scattered crossover only copies genes; with crossover_fraction = 1 there are no mutants, so
  // every gene of the next population is one of the initial population's values.
  GaOptions o = test_options({12}, 1, 4);
  o.crossover_fraction = 1.0;
  const FirstGeneration g = first_generation(o, box(2, -1, 1));
  for (const auto& x : g.population)
    for (double v : x) EXPECT_EQ(g.initial_genes.count(v), 1u);
}

TEST(Ga, CrossoverFractionZeroMakesOnlyMutants) {
  GaOptions o = test_options({12}, 1, 4);
  o.crossover_fraction = 0.0;
  o.elite_count = 0;
  const FirstGeneration g = first_generation(o, box(2, -1, 1));
  for (const auto& x : g.population)  // a mutant moves every coordinate
    for (double v : x) EXPECT_EQ(g.initial_genes.count(v), 0u);
}

TEST(Ga, StopsOnStallAfterMaxStallGenerationsOfAConstantObjective) {
  GaOptions o;
  o.population_sizes = {10};
  o.threads = 1;
  const GaResult r = run_ga(make_objective([](const std::vector<double>&) { return 1.0; }), box(2, 0, 1), o);
  EXPECT_EQ(r.stop_reason, StopReason::Stall);
  EXPECT_EQ(r.generations, 50);  // mean relative change 0 <= 1e-6 as soon as 50 generations exist
}

TEST(Ga, StopsAtTheFitnessLimit) {
  GaOptions o;
  o.fitness_limit = 1e-2;
  o.seed = 2;
  o.threads = 1;
  const GaResult r = run_ga(make_objective(sphere), box(3, -1, 1), o);
  EXPECT_EQ(r.stop_reason, StopReason::FitnessLimit);
  EXPECT_LE(r.best_fitness, 1e-2);
  EXPECT_GT(r.history[r.history.size() - 2].best_fitness, 1e-2);  // it stopped at the first generation below
}

TEST(Ga, StopsAtTheTimeLimit) {
  GaOptions o;
  o.population_sizes = {4};
  o.time_limit = 0.05;  // [s]
  o.threads = 1;
  const GaResult r = run_ga(
      make_objective([](const std::vector<double>& x) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        return sphere(x);
      }),
      box(2, -1, 1), o);
  EXPECT_EQ(r.stop_reason, StopReason::TimeLimit);
  EXPECT_GE(r.wall_seconds, 0.05);
  EXPECT_LT(r.generations, 200);  // the default maximum (100 * 2) was not reached
}

TEST(Ga, MaxGenerationsDefaultIsHundredTimesTheVariables) {
  GaOptions o;
  o.population_sizes = {6};
  o.max_stall_generations = 1000;  // the stall rule needs 1000 generations: cannot fire first
  o.threads = 1;
  const GaResult r = run_ga(make_objective(sphere), box(1, -1, 1), o);
  EXPECT_EQ(r.options.max_generations, 100);
  EXPECT_EQ(r.stop_reason, StopReason::MaxGenerations);
  EXPECT_EQ(r.generations, 100);
  EXPECT_EQ(r.history.size(), 101u);  // generation 0 is the initial population
}

TEST(Ga, OnePopulationLogsThatMigrationDoesNothing) {
  const GaOptions o = test_options({10}, 2, 0);
  std::vector<std::string> lines;
  run_ga(make_objective(sphere), box(2, -1, 1), o, {}, [&](const std::string& s) { lines.push_back(s); });
  bool found = false;
  for (const auto& s : lines) found |= s.find("migration") != std::string::npos && s.find("no effect") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(Ga, MigrationMovesIndividualsBetweenSubPopulations) {
  // Sub-population 0 starts as ten copies of one point; with crossover only (no mutation) it can
  // change only by receiving migrants from sub-population 1.
  auto run = [](double fraction) {
    GaOptions o = test_options({10, 10}, 3, 9);
    o.crossover_fraction = 1.0;
    o.migration_fraction = fraction;
    o.migration_interval = 1;
    o.initial_individuals.assign(10, std::vector<double>{0.9, 0.9});
    const GaResult r = run_ga(make_objective(sphere), Bounds{{-1, -1}, {1, 1}}, o);
    int changed = 0;
    for (int i = 0; i < 10; ++i) changed += r.final_population[i] != std::vector<double>{0.9, 0.9};
    return changed;
  };
  EXPECT_EQ(run(0.0), 0);
  EXPECT_GT(run(0.2), 0);
}

TEST(Ga, FailedEvaluationsGetThePenaltyAndTheRunContinues) {
  GaOptions o = test_options({20}, 20, 5);
  o.threads = 2;
  o.penalty = 1e6;
  // Half of the box fails (as a simulation without equilibrium would), a corner throws.
  const Objective f = [](const std::vector<double>& x, double* v) {
    if (x[0] > 0.5 && x[1] > 0.5) throw std::runtime_error("diverged");
    if (x[0] > 0.0) return false;
    *v = sphere({x[0] + 0.5, x[1]});
    return true;
  };
  const GaResult r = run_ga(f, box(2, -1, 1), o);
  EXPECT_GT(r.stats.failures, 0);
  EXPECT_EQ(r.generations, 20);
  EXPECT_LE(r.best_x[0], 0.0);  // the best lies in the feasible half
  EXPECT_LT(r.best_fitness, 1e6);
  for (const GenerationRecord& g : r.history) {
    EXPECT_LT(g.mean_fitness, 1e6);  // the mean leaves the failures out
  }
  EXPECT_GT(r.history[0].failed, 0);
}

TEST(Ga, SameSeedGivesBitIdenticalHistoriesForOneAndTwoThreads) {
  // Evaluation times vary with x, so the two workers finish in a different order each run.
  const Objective f = make_objective([](const std::vector<double>& x) {
    std::this_thread::sleep_for(std::chrono::microseconds(x[0] > 0 ? 200 : 20));
    return ackley(x);
  });
  std::string csv[2];
  std::vector<GenerationRecord> hist[2];
  for (int t = 0; t < 2; ++t) {
    GaOptions o = test_options({16, 8}, 25, 77);
    o.migration_interval = 5;
    o.threads = t + 1;
    const GaResult r = run_ga(f, box(3, -5, 5), o);
    hist[t] = r.history;
    std::ostringstream s;
    write_history_csv(s, r.history, {"x", "y", "z"});
    csv[t] = s.str();
  }
  ASSERT_EQ(hist[0].size(), hist[1].size());
  for (std::size_t g = 0; g < hist[0].size(); ++g) {
    EXPECT_EQ(hist[0][g].best_fitness, hist[1][g].best_fitness);  // exact equality: bit-identical
    EXPECT_EQ(hist[0][g].best_x, hist[1][g].best_x);
    EXPECT_EQ(hist[0][g].evaluations, hist[1][g].evaluations);
    const double m0 = hist[0][g].mean_fitness, m1 = hist[1][g].mean_fitness;
    EXPECT_EQ(std::memcmp(&m0, &m1, sizeof m0), 0);
  }
  EXPECT_EQ(csv[0], csv[1]);
}

TEST(Ga, InvalidBoundsAreRejected) {
  EXPECT_THROW(run_ga(make_objective(sphere), Bounds{{1.0}, {1.0}}, GaOptions{}), std::invalid_argument);
  GaOptions o;
  o.initial_individuals = {{5.0}};
  EXPECT_THROW(run_ga(make_objective(sphere), Bounds{{0.0}, {1.0}}, o), std::invalid_argument);
}

}  // namespace
}  // namespace femdem::identification

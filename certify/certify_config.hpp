#pragma once
// Data only, plus its range check: the budget of the certificates (study table [certify];
// certify/certify.hpp uses it).
#include <cmath>
#include <string>

#include "common/errors.hpp"

namespace afsmc::certify {

struct CertifyConfig {
  long max_boxes = 20000;            // enclosures per branch-and-bound run (deterministic budget)
  double max_seconds = 0.0;          // wall-clock cap per run [s], 0 = none; reaching it gives INCONCLUSIVE
  int threads = 0;                   // worker threads, 0 = hardware concurrency (results do not depend on it)
  double constant_tolerance = 0.01;  // relative bracket width (upper − attained)/attained that closes λ_min, μ, β1
  double beta2_tolerance = 0.05;     // the same for β2
  double constant_slack = 0.0;       // O9.bound and O10.adequacy use the proven constants × (1 + this)
  // Each run's box cut into this many pieces, each a run of its own with the budget above, their results
  // combined (certify/branch_bound.hpp); 1: none. More pieces: up to that many times the work, in runs that
  // N shards share, and other certified figures (each piece has its own best-first order and budget).
  int pieces = 1;
};

constexpr int kMaxPieces = 4096;

// Throws InputError naming the key (path + ".max_boxes", ...) when a value is out of range.
inline void validate(const CertifyConfig& c, const std::string& path = "certify") {
  auto require = [&](bool ok, const char* key, const std::string& reason) {
    if (!ok) throw InputError(path + "." + key, reason);
  };
  require(c.max_boxes >= 1, "max_boxes", "must be >= 1 (got " + std::to_string(c.max_boxes) + ")");
  require(std::isfinite(c.max_seconds) && c.max_seconds >= 0, "max_seconds", "must be a finite number >= 0");
  require(c.threads >= 0, "threads", "must be >= 0 (got " + std::to_string(c.threads) + ")");
  require(std::isfinite(c.constant_tolerance) && c.constant_tolerance > 0, "constant_tolerance", "must be > 0");
  require(std::isfinite(c.beta2_tolerance) && c.beta2_tolerance > 0, "beta2_tolerance", "must be > 0");
  require(std::isfinite(c.constant_slack) && c.constant_slack >= 0, "constant_slack", "must be a finite number >= 0");
  require(c.pieces >= 1 && c.pieces <= kMaxPieces, "pieces",
          "must be in 1.." + std::to_string(kMaxPieces) + " (got " + std::to_string(c.pieces) + ")");
}

}  // namespace afsmc::certify

#pragma once
// The runs the entries of certificate_registry() call, one per certificate.
#include <vector>

#include "certify/certificate_registry.hpp"

namespace afsmc::certify {

// Stability (certify/certify.cpp).
std::vector<Evidence> run_lambda_min(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_mu(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_beta1(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_beta2(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_bound(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_adequacy(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_force(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_bound_robust(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_adequacy_robust(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_decrease(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_own_decrease(const Certificate& self, CertifyContext& c);

// Trajectory sets (certify/reaching.cpp).
std::vector<Evidence> run_reaching(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_invariant(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_settling(const Certificate& self, CertifyContext& c);
std::vector<Evidence> run_sampled(const Certificate& self, CertifyContext& c);

}  // namespace afsmc::certify

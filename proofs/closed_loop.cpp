#include "proofs/closed_loop.hpp"

namespace afsmc::proofs {

template ClosedLoopPoint<double> closed_loop(const ProofSystem&, const RegionPoint<double>&);
template ClosedLoopPoint<AutoDiff> closed_loop(const ProofSystem&, const RegionPoint<AutoDiff>&);
template ClosedLoopPoint<NarrowAutoDiff> closed_loop(const ProofSystem&, const RegionPoint<NarrowAutoDiff>&);

}  // namespace afsmc::proofs

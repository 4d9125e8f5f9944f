// dropgrid's kernels for SUNDIALS's serial N_Vector operations.
//
// Debian's SUNDIALS 6.4.1 is built without optimisation: its serial vector operations keep
// their loop counters on the stack (see the disassembly of N_VLinearSum_Serial), and on the M37
// model they took half of an ERK run. SUNDIALS lets a program supply its own operations through
// the vector's table of function pointers; install_vector_kernels() replaces the ones the
// integrators call per step with compiled loops of this build, including the fused operations
// (linear combination, scale-add-multi, multiple dot products) that the stock serial vector
// leaves disabled. Every clone SUNDIALS makes copies the table, so one call on the vector given
// to CVodeInit / ERKStepCreate covers every work vector.
//
// Long vectors (at least kParallelThreshold entries) are processed by OpenMP threads. Reductions
// (norms, dot products) sum fixed blocks of kReductionBlock entries and then the block sums in
// order, so their results do not depend on the number of threads.
#pragma once

#include <sundials/sundials_nvector.h>

namespace dropgrid {

inline constexpr long kReductionBlock = 4096;

/// Replaces the serial vector's operations by dropgrid's kernels. `v` must be a serial N_Vector.
void install_vector_kernels(N_Vector v);

}  // namespace dropgrid

#pragma once
// The SUNDIALS serial N_Vector operations that IDA calls at every step, compiled with the
// project's optimisation, for ImplicitTrackSolver.
//
// Why: Debian 12's SUNDIALS 6.4.1 (libsundials-ida6, libsundials-nvecserial6) is built without
// optimisation (its N_VConst_Serial keeps the loop index on the stack: gdb -batch -ex
// "disassemble N_VConst_Serial" /usr/lib/x86_64-linux-gnu/libsundials_ida.so.6). IDA's own
// vector work on its 2n values (predictor, error weights, norms, history updates, about 30
// passes per step) then cost about 70 % of an IDA coupling step on the refined tangent track:
// N_VWrmsNorm 0.6 ms and N_VLinearSum 0.25 ms on 43,640 values, against 0.11 and 0.10 ms for the
// same loops compiled -O3 (one run on this project's machine).
//
// Same arithmetic: every element-wise operation keeps the serial vector's case split (e.g.
// N_VLinearSum's z = x + y for a = b = 1, c(x + y) for a = b) and is bit-identical to the
// library's; the weighted norms sum in four partial sums, within the bound of recursive
// summation of the library's index-order sum (tests/fe_track/test_serial_vector_ops.cpp compares
// each one with libsundials'). Operations not replaced keep the library's.
#include <sundials/sundials_nvector.h>

namespace vti::fe {

// Replaces the per-step operations of a serial vector (N_VNew_Serial) in its ops table; the
// vectors IDA clones from it (N_VClone copies the table) inherit them.
void use_compiled_serial_ops(N_Vector v);

// IDA's error weights for scalar rtol and vector atol in one pass (for IDAWFtolerances):
// ewt_i = 1 / (rtol |y_i| + atol_i), -1 if one is not positive. The same operations as IDA's
// own IDAEwtSet for IDASVtolerances (N_VAbs, N_VLinearSum, N_VMin, N_VInv: four passes, N_VMin
// the library's unoptimised one), bit-identical.
int error_weights(N_Vector y, N_Vector ewt, double rtol, N_Vector atol);

}  // namespace vti::fe

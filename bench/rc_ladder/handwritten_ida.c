/* Hand-written IDA + KLU baseline for the RC ladder benchmark.
 *
 * The circuit (bench/README.md): a 1 V source drives node 0; cell k has
 * R = 1 kOhm from node k-1 to node k and C = 1 uF from node k to ground.
 * Unknowns are the N node voltages v_1..v_N (v_0 = 1 V is known), and
 *
 *   F_k = C*v_k' - (v_{k-1} - v_k)/R + (v_k - v_{k+1})/R,
 *
 * where the last term is absent for k = N (no right neighbour). The iteration
 * matrix dF/dv + cj*dF/dv' is tridiagonal and is given analytically in CSC
 * form to SUNLinSol_KLU, so this is the fastest a generic IDA+KLU driver can be
 * on this model: causeway is measured against it.
 *
 * Settings match the causeway run: rtol = atol = 1e-6, stop time 10 ms set
 * with IDASetStopTime, IDA_NORMAL calls at each of the 101 output times
 * (0.1 ms apart), default maximum order. The initial values are consistent
 * (v = 0, v_1' = 1/(RC), other v_k' = 0), so no IDACalcIC is needed.
 *
 * Usage: handwritten_ida N [OUT.csv]
 * Prints key = value lines (timings, IDA statistics, v_1 and v_N at 10 ms);
 * with OUT.csv also writes time, v_1, v_N at every output time, as causeway
 * does, so both runs pay for the same output.
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime with -std=c11 */
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <time.h>

static const double kResistance = 1e3;    /* Ohm */
static const double kCapacitance = 1e-6;  /* F */
static const double kSourceVoltage = 1.0; /* V */
static const double kStopTime = 10e-3;    /* s */
static const double kInterval = 0.1e-3;   /* s */
static const int kOutputIntervals = 100;  /* 101 rows including t = 0 */
static const double kTolerance = 1e-6;    /* relative and absolute */

typedef struct {
  sunindextype cells;
} Ladder;

static double wall_seconds(void) {
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

/* Exits with the name of the SUNDIALS call that failed: a baseline that
 * silently fails would make every ratio meaningless. */
static void check_flag(int flag, const char* call) {
  if (flag < 0) {
    fprintf(stderr, "handwritten_ida: %s failed with flag %d\n", call, flag);
    exit(1);
  }
}

static void check_pointer(const void* pointer, const char* call) {
  if (pointer == NULL) {
    fprintf(stderr, "handwritten_ida: %s returned NULL\n", call);
    exit(1);
  }
}

static int ladder_residual(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* user_data) {
  (void)t;
  const sunindextype n = ((const Ladder*)user_data)->cells;
  const sunrealtype* v = N_VGetArrayPointer(y);
  const sunrealtype* dv = N_VGetArrayPointer(yp);
  sunrealtype* res = N_VGetArrayPointer(r);
  const double conductance = 1.0 / kResistance;
  for (sunindextype k = 0; k < n; ++k) {
    const double left = (k == 0) ? kSourceVoltage : v[k - 1];
    double current_out = 0.0;
    if (k + 1 < n) current_out = (v[k] - v[k + 1]) * conductance;
    res[k] = kCapacitance * dv[k] - (left - v[k]) * conductance + current_out;
  }
  return 0;
}

/* J = dF/dv + cj*dF/dv', tridiagonal; column k holds rows k-1, k, k+1. */
static int ladder_jacobian(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector r,
                           SUNMatrix jac, void* user_data, N_Vector tmp1, N_Vector tmp2,
                           N_Vector tmp3) {
  (void)t, (void)y, (void)yp, (void)r, (void)tmp1, (void)tmp2, (void)tmp3;
  const sunindextype n = ((const Ladder*)user_data)->cells;
  sunindextype* column_starts = SUNSparseMatrix_IndexPointers(jac);
  sunindextype* row_indices = SUNSparseMatrix_IndexValues(jac);
  sunrealtype* values = SUNSparseMatrix_Data(jac);
  const double conductance = 1.0 / kResistance;
  sunindextype nonzero = 0;
  for (sunindextype k = 0; k < n; ++k) {
    column_starts[k] = nonzero;
    if (k > 0) { /* dF_{k-1}/dv_k: the current from node k-1 into node k */
      row_indices[nonzero] = k - 1;
      values[nonzero++] = -conductance;
    }
    row_indices[nonzero] = k;
    values[nonzero++] = cj * kCapacitance + ((k + 1 < n) ? 2.0 : 1.0) * conductance;
    if (k + 1 < n) { /* dF_{k+1}/dv_k */
      row_indices[nonzero] = k + 1;
      values[nonzero++] = -conductance;
    }
  }
  column_starts[n] = nonzero;
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || atol(argv[1]) < 1) {
    fprintf(stderr, "usage: handwritten_ida N [OUT.csv]\n");
    return 2;
  }
  Ladder ladder = {.cells = (sunindextype)atol(argv[1])};
  const sunindextype n = ladder.cells;
  FILE* csv = NULL;
  if (argc == 3) {
    csv = fopen(argv[2], "w");
    check_pointer(csv, "fopen");
  }

  const double setup_start = wall_seconds();
  SUNContext context;
  check_flag(SUNContext_Create(NULL, &context), "SUNContext_Create");
  N_Vector y = N_VNew_Serial(n, context);
  N_Vector yp = N_VNew_Serial(n, context);
  check_pointer(y, "N_VNew_Serial");
  check_pointer(yp, "N_VNew_Serial");
  N_VConst(0.0, y);
  N_VConst(0.0, yp);
  /* At t = 0 only the first capacitor carries current: C*v_1' = (1 V - 0)/R. */
  N_VGetArrayPointer(yp)[0] = kSourceVoltage / (kResistance * kCapacitance);

  void* ida = IDACreate(context);
  check_pointer(ida, "IDACreate");
  check_flag(IDAInit(ida, ladder_residual, 0.0, y, yp), "IDAInit");
  check_flag(IDASStolerances(ida, kTolerance, kTolerance), "IDASStolerances");
  check_flag(IDASetUserData(ida, &ladder), "IDASetUserData");
  check_flag(IDASetStopTime(ida, kStopTime), "IDASetStopTime");
  SUNMatrix jac = SUNSparseMatrix(n, n, 3 * n - 2, CSC_MAT, context);
  check_pointer(jac, "SUNSparseMatrix");
  SUNLinearSolver solver = SUNLinSol_KLU(y, jac, context);
  check_pointer(solver, "SUNLinSol_KLU");
  check_flag(IDASetLinearSolver(ida, solver, jac), "IDASetLinearSolver");
  check_flag(IDASetJacFn(ida, ladder_jacobian), "IDASetJacFn");
  const double setup_seconds = wall_seconds() - setup_start;

  const double integrate_start = wall_seconds();
  const sunrealtype* v = N_VGetArrayPointer(y);
  if (csv) {
    fprintf(csv, "time,v_1,v_N\n");
    fprintf(csv, "%.17g,%.17g,%.17g\n", 0.0, v[0], v[n - 1]);
  }
  sunrealtype t = 0.0;
  for (int k = 1; k <= kOutputIntervals; ++k) {
    const sunrealtype t_out = (k == kOutputIntervals) ? kStopTime : k * kInterval;
    check_flag(IDASolve(ida, t_out, &t, y, yp, IDA_NORMAL), "IDASolve");
    if (csv) fprintf(csv, "%.17g,%.17g,%.17g\n", t, v[0], v[n - 1]);
  }
  const double integrate_seconds = wall_seconds() - integrate_start;
  if (csv) fclose(csv);

  long steps = 0, residual_evals = 0, jac_evals = 0, residual_evals_ls = 0;
  long nonlinear_iterations = 0, error_test_fails = 0;
  check_flag(IDAGetNumSteps(ida, &steps), "IDAGetNumSteps");
  check_flag(IDAGetNumResEvals(ida, &residual_evals), "IDAGetNumResEvals");
  check_flag(IDAGetNumJacEvals(ida, &jac_evals), "IDAGetNumJacEvals");
  check_flag(IDAGetNumLinResEvals(ida, &residual_evals_ls), "IDAGetNumLinResEvals");
  check_flag(IDAGetNumNonlinSolvIters(ida, &nonlinear_iterations), "IDAGetNumNonlinSolvIters");
  check_flag(IDAGetNumErrTestFails(ida, &error_test_fails), "IDAGetNumErrTestFails");

  printf("N = %ld\n", (long)n);
  printf("setup_seconds = %.6f\n", setup_seconds);
  printf("integrate_seconds = %.6f\n", integrate_seconds);
  printf("total_seconds = %.6f\n", setup_seconds + integrate_seconds);
  printf("steps = %ld\n", steps);
  printf("residual_evals = %ld\n", residual_evals + residual_evals_ls);
  printf("jac_evals = %ld\n", jac_evals);
  printf("nonlinear_iterations = %ld\n", nonlinear_iterations);
  printf("error_test_fails = %ld\n", error_test_fails);
  printf("v_first_10ms = %.10f\n", v[0]);
  printf("v_last_10ms = %.10e\n", v[n - 1]);

  IDAFree(&ida);
  SUNLinSolFree(solver);
  SUNMatDestroy(jac);
  N_VDestroy(y);
  N_VDestroy(yp);
  SUNContext_Free(&context);
  return 0;
}

#pragma once
// SolverError: the run started and the numerical solver gave up (the CLI exits
// with status 3). It names the time of failure and the unknowns IDA was least
// able to control, so a person knows where to look in the model.
#include <stdexcept>
#include <string>
#include <vector>

namespace causeway::solve {

class SolverError : public std::runtime_error {
 public:
  // what(): "solver failed at t = 0.001234 s: <reason>; largest errors in: a, b, c"
  // (the last part only when suspects is not empty).
  SolverError(double time, std::string reason, std::vector<std::string> suspects = {});

  double time;                        // simulation time reached when the solver failed
  std::string reason;                 // the solver's own diagnosis, e.g. the IDA flag
  std::vector<std::string> suspects;  // unknowns with the largest weighted local error
};

}  // namespace causeway::solve

#pragma once
// Progress of a simulation on stderr, for runs long enough that a person waits:
// silent for the first second of wall time, then at most four updates a second,
//   "simulating: 45% (t = 4.5e-03 of 1.0e-02 s), 1234 steps, 2.1 s elapsed"
// On a terminal the line is rewritten in place with '\r'; in a log file a new
// line is printed only each time another 10% is done.
#include <chrono>
#include <cstdio>
#include <string>

namespace causeway::solve {

// The text of one update, without '\r' or newline.
std::string progress_line(double time, double start_time, double stop_time, long steps,
                          double elapsed_seconds);

class Progress {
 public:
  // enabled = false makes every call a no-op. stream is normally stderr.
  Progress(double start_time, double stop_time, bool enabled = true, std::FILE* stream = stderr);
  ~Progress();  // calls finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // The simulation has reached `time` after `steps` solver steps.
  void update(double time, long steps);
  // Ends the line with a newline if anything was printed. Idempotent.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  double start_time_;
  double stop_time_;
  bool enabled_;
  std::FILE* stream_;
  bool terminal_;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_print_{};
  int last_decile_ = -1;  // the 10% band last printed when not on a terminal
  bool printed_ = false;
};

}  // namespace causeway::solve

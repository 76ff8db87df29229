// runs scripts/plot_run.py RUN_DIR as a child process with a time bound
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace picket::monitor {

// plot_run.py's exit status when matplotlib cannot be imported
inline constexpr int kPlotExitNoMatplotlib = 3;

struct PlotOutcome {
  bool ok{false};                  // the script ran and exited 0
  std::string note;                // what went wrong, for the report (empty when ok)
  std::vector<std::string> plots;  // PNG file names found in the run folder afterwards
};

// Runs `python3 script run_dir` (stdout and stderr to run_dir/plots.log), killing it after
// `timeout`; never throws.
PlotOutcome run_plot_script(const std::filesystem::path& script, const std::filesystem::path& run_dir,
                            std::chrono::seconds timeout);

// The PNG file names in `run_dir`, sorted.
std::vector<std::string> list_plots(const std::filesystem::path& run_dir);

}  // namespace picket::monitor

// Running a helper program (gnuplot) without a shell: no quoting, no injection.
#pragma once

#include <string>
#include <vector>

namespace auv::sim {

/// Runs args[0] (looked up in PATH) with the rest as its arguments and waits; returns its
/// exit status, or -1 when it could not be started or did not exit normally.
int run_program(const std::vector<std::string>& args);

/// A gnuplot single-quoted string: a quote is written twice.
std::string gnuplot_quoted(const std::string& text);

}  // namespace auv::sim

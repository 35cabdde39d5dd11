#pragma once
// The body every node's main() shares: parse the flags, set up the log,
// build the node, route SIGINT/SIGTERM to its stop(), run it, and turn a
// bad input into one line on stderr and exit code 2.

#include "rigorpush/common/dds/node_options.hpp"
#include "rigorpush/common/dds/stop_signal.hpp"
#include "rigorpush/common/scenario.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace rp::dds {

/// `signals` must have been constructed first in main(), before any DDS
/// thread exists. `Options` has a `common` member of type CommonFlags.
/// `log_name` is called after the flags are parsed (it may use them).
template <typename Node, typename Options, typename LogName>
int run_node(int argc, char** argv, StopSignal& signals, CLI::App& app, Options& opts, LogName log_name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  opts.common.setup_logging(std::string(log_name()));
  try {
    Node node(opts);
    signals.on_stop([&node] { node.stop(); });
    const int rc = node.run();
    signals.on_stop({});
    return rc;
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";  // already names the file and field
    return 2;
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace rp::dds

#include "cli/serve_command.h"

#include <cstdio>
#include <memory>

#include "cli/arguments.h"
#include "cli/interrupts.h"
#include "engine/util/text_checks.h"
#include "serve/server.h"

namespace forage::cli {

namespace {

struct ServeCommandOptions {
  std::string db = "lineage.db";
  std::string port = "8080";
  std::string bind = "127.0.0.1";
  std::string threads = "8";
  bool allow_compute = false;
};

int RunServe(const ServeCommandOptions& o) {
  Result<uint64_t> port = Integer("--port", o.port, 0, 65535);
  if (!port.ok()) return Fail(port.status());
  Result<uint64_t> threads = Integer("--threads", o.threads, 1, 256);
  if (!threads.ok()) return Fail(threads.status());
  if (o.bind.empty() || o.bind.size() > 255 ||
      o.bind.find_first_of(" /\\\"'<>") != std::string::npos)
    return Fail(
        Status::InvalidInput("--bind: '" + o.bind + "' is not an address (such as 127.0.0.1)"));
  serve::ServeOptions options{o.db, o.bind, static_cast<int>(*port), static_cast<int>(*threads),
                              o.allow_compute};
  StopSafelyOnSignals();
  const bool loopback = o.bind == "127.0.0.1" || o.bind == "::1" || o.bind == "localhost";
  Status served = serve::Serve(options, [&](int bound) {
    const std::string host = o.bind.find(':') != std::string::npos ? "[" + o.bind + "]" : o.bind;
    std::printf("serving %s %s at http://%s:%d/ (Ctrl-C stops)\n", EscapeControl(o.db).c_str(),
                o.allow_compute ? "(measuring maps and assays from the page)" : "read-only",
                host.c_str(), bound);
    if (!loopback)
      std::printf(
          "note: bound to %s, not 127.0.0.1: anyone who can reach this address can read the "
          "store\n",
          host.c_str());
    std::fflush(stdout);
  });
  if (!served.ok()) return Fail(served);
  if (o.allow_compute) {
    std::printf("stopped\n");
  } else {
    std::printf("stopped; %s is unchanged\n", EscapeControl(o.db).c_str());
  }
  return 0;
}

}  // namespace

void AddServeCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ServeCommandOptions>();
  CLI::App* serve =
      app.add_subcommand("serve", "The store as a local website, read-only (docs/serve.md)");
  serve->add_option("--db", o->db, "Lineage store")->check(NonEmptyPath())->capture_default_str();
  serve->add_option("--port", o->port, "Port (0: any free one, printed)")->capture_default_str();
  serve->add_option("--bind", o->bind, "Address to listen on")->capture_default_str();
  serve->add_option("--threads", o->threads, "Requests answered at once")->capture_default_str();
  serve->add_flag("--allow-compute", o->allow_compute,
                  "Let an organism's page measure its map or assay, stored as forage map and "
                  "forage assay store them");
  serve->callback([o, exit_code] { *exit_code = RunServe(*o); });
}

}  // namespace forage::cli

// `forage serve`: a web server over one lineage store (cpp-httplib). GET only; every page is
// built from the store (serve/pages.h), an organism's 3D viewer simulated again on request
// (serve/organism_watch.h), and nothing is written to the store, unless the server was started
// with `allow_compute`: then an organism's page may measure its map or assay, stored as the CLI
// stores it (serve/measure_request.h), through a POST that carries the server's own token.
// Bound to 127.0.0.1 unless told otherwise, and then it answers only requests that name the
// address it was reached at (a page of another site cannot make a browser read the store).
#pragma once

#include <functional>
#include <string>

#include "engine/util/status.h"

namespace forage::serve {

struct ServeOptions {
  std::string db;
  std::string bind = "127.0.0.1";
  int port = 8080;  // 0: any free port
  int threads = 8;  // requests answered at once
  bool allow_compute = false;
};

// Serves until a stop is requested (engine/util/stop_request.h: SIGINT, SIGTERM); calls
// `listening` with the port once requests are answered.
Status Serve(const ServeOptions& options, const std::function<void(int port)>& listening);

}  // namespace forage::serve

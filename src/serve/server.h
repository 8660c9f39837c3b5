// `forage serve`: a read-only web server over one lineage store (cpp-httplib). GET only; every
// page is built from the store (serve/pages.h) and nothing is ever written to it. Bound to
// 127.0.0.1 unless told otherwise, and then it answers only requests that name the address it
// was reached at (a page of another site cannot make a browser read the store).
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
};

// Serves until a stop is requested (engine/util/stop_request.h: SIGINT, SIGTERM); calls
// `listening` with the port once requests are answered.
Status Serve(const ServeOptions& options, const std::function<void(int port)>& listening);

}  // namespace forage::serve

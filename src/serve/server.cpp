#include "serve/server.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <regex>
#include <thread>

#include "engine/util/stop_request.h"
#include "serve/measure_request.h"
#include "serve/organism_watch.h"
#include "serve/pages.h"
#include "serve/store_reader.h"

// Last: httplib.h brings <resolv.h>, whose `res` macro breaks any header after it (Eigen's).
#include <httplib.h>

namespace forage::serve {

namespace {

Query QueryOf(const httplib::Request& request) {
  Query query;
  for (const auto& [name, value] : request.params) query.emplace(name, value);
  return query;
}

void Send(httplib::Response& response, const Reply& reply) {
  response.status = reply.status;
  response.set_content(reply.body, reply.content_type.c_str());
  // The pages embed nothing from elsewhere and run no script, but for the 3D viewer, whose
  // page carries its own (three.js inlined) and is framed by the organism's page only.
  response.set_header("Content-Security-Policy",
                      reply.runs_script
                          ? "default-src 'none'; script-src 'unsafe-inline'; style-src "
                            "'unsafe-inline'; img-src 'self' data: blob:; frame-ancestors 'self'"
                          : "default-src 'none'; style-src 'unsafe-inline'; img-src 'self' data:; "
                            "frame-src 'self'; form-action 'self'; frame-ancestors 'self'");
  response.set_header("X-Content-Type-Options", "nosniff");
  response.set_header("Cache-Control", "no-store");
  response.set_header("Referrer-Policy", "no-referrer");
}

// The token the measuring forms carry: 128 random bits, new each time the server starts, so
// that only a page this server served can ask it to measure (a page of another site can post
// a form to localhost, but cannot read the token).
std::string NewToken() {
  std::random_device device;
  std::string token;
  char digits[9];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(digits, sizeof digits, "%08x", static_cast<unsigned>(device()));
    token += digits;
  }
  return token;
}

bool MeasurePath(const std::string& path) {
  static const std::regex pattern("/organism/[^/]*/measure");
  return std::regex_match(path, pattern);
}

// Whether the request's Host names this server: the bound address or, on a loopback address,
// localhost; anything else is a page of another site reaching it through DNS.
bool HostAllowed(const std::string& host, const ServeOptions& o, int port) {
  const std::string p = ":" + std::to_string(port);
  if (host == o.bind + p || host == o.bind) return true;
  const bool loopback = o.bind == "127.0.0.1" || o.bind == "::1" || o.bind == "localhost";
  if (loopback) {
    for (const char* name : {"localhost", "127.0.0.1", "[::1]"})
      if (host == std::string(name) + p || host == name) return true;
  }
  return o.bind == "0.0.0.0" || o.bind == "::";  // every address: the user chose to be reached
}

}  // namespace

Status Serve(const ServeOptions& o, const std::function<void(int port)>& listening) {
  StoreReader reader(o.db);
  // A path that is not a store is refused before anything listens.
  if (Result<store::LineageStore*> first = reader.Get(); !first.ok()) return first.status();

  httplib::Server server;
  const int threads = o.threads;
  server.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<size_t>(threads));
  };
  server.set_read_timeout(5, 0);
  server.set_write_timeout(10, 0);
  server.set_keep_alive_max_count(100);
  server.set_payload_max_length(64 * 1024);
  int port = o.port;

  server.set_pre_routing_handler([&](const httplib::Request& request, httplib::Response& response) {
    if (!HostAllowed(request.get_header_value("Host"), o, port)) {
      Send(response, ErrorPage(400, "this server answers requests for " + o.bind + ":" +
                                        std::to_string(port) + " only"));
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.method == "POST" && MeasurePath(request.path)) {
      if (!o.allow_compute) {
        Send(response, ErrorPage(403,
                                 "this server only reads: start forage serve with "
                                 "--allow-compute to measure from the page"));
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    }
    if (request.method != "GET" && request.method != "HEAD") {
      Send(response, ErrorPage(405, request.method + ": forage serve only reads (GET)"));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  server.Get("/",
             [&](const httplib::Request&, httplib::Response& r) { Send(r, StorePage(reader)); });
  server.Get(R"(/experiment/([^/]*))", [&](const httplib::Request& q, httplib::Response& r) {
    Send(r, ExperimentPage(reader, q.matches[1]));
  });
  server.Get(R"(/run/([^/]*))", [&](const httplib::Request& q, httplib::Response& r) {
    Send(r, RunPage(reader, q.matches[1], QueryOf(q)));
  });
  const std::string token = o.allow_compute ? NewToken() : std::string();
  server.Get(R"(/organism/([^/]*))", [&](const httplib::Request& q, httplib::Response& r) {
    Send(r, OrganismPage(reader, q.matches[1], token));
  });
  server.Get(R"(/organism/([^/]*)/watch)", [&](const httplib::Request& q, httplib::Response& r) {
    Send(r, OrganismWatchPage(reader, q.matches[1], QueryOf(q)));
  });
  server.Post(R"(/organism/([^/]*)/measure)", [&](const httplib::Request& q, httplib::Response& r) {
    const Query form = QueryOf(q);
    const auto given = form.find("token");
    if (given == form.end() || given->second != token) {
      Send(r, ErrorPage(403,
                        "this request did not come from a page of this server (its token "
                        "is missing or stale: reload the organism's page)"));
      return;
    }
    const auto kind = form.find("kind");
    Send(r, MeasureFromPage(o.db, q.matches[1], kind == form.end() ? "" : kind->second, 0));
  });
  server.Get(R"(/world/([^/]*))", [&](const httplib::Request& q, httplib::Response& r) {
    Send(r, WorldPage(reader, q.matches[1]));
  });
  server.Get("/sql", [&](const httplib::Request& q, httplib::Response& r) {
    Send(r, SqlPage(reader, QueryOf(q)));
  });
  server.set_error_handler([](const httplib::Request& q, httplib::Response& r) {
    if (r.status == 404 && r.body.empty()) {
      const std::string path = q.path.size() > 80 ? q.path.substr(0, 80) + "..." : q.path;
      Send(r, ErrorPage(404, "no page " + path + " (the store's pages start at /)"));
    }
  });
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& r, std::exception_ptr) {
        Send(r, ErrorPage(500, "the page failed to build; the store is unchanged"));
      });

  if (o.port == 0) {
    port = server.bind_to_any_port(o.bind.c_str());
    if (port < 0) return Status::IoError("--bind " + o.bind + ": cannot listen there");
  } else if (!server.bind_to_port(o.bind.c_str(), o.port)) {
    return Status::IoError("--bind " + o.bind + " --port " + std::to_string(o.port) +
                           ": cannot listen there (in use, or not an address of this machine)");
  }
  std::atomic<bool> done{false};
  std::thread stopper([&] {
    while (!done.load() && StopRequested() == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    server.stop();
  });
  listening(port);
  const bool served = server.listen_after_bind();
  done = true;
  stopper.join();
  if (!served && StopRequested() == 0) return Status::IoError("the server stopped listening");
  return Status::Ok();
}

}  // namespace forage::serve

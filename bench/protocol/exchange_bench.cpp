// Exchange cost: the time of one window's exchange, orchestrator to solver and back, through
// the real code path (envelope, payload conversion, participant::serve loop on the solver
// side), beside a bare ZeroMQ ROUTER/DEALER ping-pong of the same bytes measured in the same
// run. Payloads of 0, 10^3 and 10^5 grain records (96 bytes each), over ipc:// and
// tcp://127.0.0.1. Prints the median microseconds per exchange and the overhead.
//
// usage: exchange_bench [--quick]
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>
#include <zmq.hpp>

#include "common/participant/main.hpp"
#include "common/participant/solver.hpp"
#include "common/protocol/envelope.hpp"
#include "common/run/memory.hpp"
#include "common/transport/socket.hpp"
#include "messages.pb.h"

namespace {
using namespace dfb;
namespace v1 = protocol::v1;
using Clock = std::chrono::steady_clock;

// A solver that returns the grains it is given, doing no work: only the exchange is timed.
class Echo : public participant::Solver {
 public:
  std::string program() const override { return "echo"; }
  participant::TimeStep configure(const participant::ConfigureContext&, data::Payload&) override {
    return {1, "none"};
  }
  void advance(const participant::Interval&, const data::Payload& in, data::Payload& out) override {
    out.has_grains = true;
    out.grains = in.grains;
  }
  participant::Diagnostics report() override { return {}; }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

v1::GrainStates make_grains(std::size_t n) {
  v1::GrainStates g;
  for (std::size_t i = 0; i < n; ++i) {
    g.add_id(i + 1);
    g.add_radius(0.1);
    g.add_mass(1.0);
    for (int d = 0; d < 3; ++d) {
      g.add_position(i + d * 0.5);
      g.add_velocity(1.0);
      g.add_angular_velocity(0.0);
    }
  }
  return g;
}

// Protocol round trips: Advance with n grains out, Report with n grains back.
std::pair<double, std::size_t> protocol_exchange(const std::string& endpoint, std::size_t n,
                                                 int reps) {
  transport::Hub hub(endpoint);
  const std::string run_id = "bench";
  Echo echo;
  std::thread solver([&] {
    participant::ServeOptions options;
    options.endpoint = hub.endpoint();
    options.role = "dem";
    options.run_id = run_id;
    participant::serve(echo, options);
  });
  protocol::Session session(run_id, "dem");
  transport::Received in;
  v1::Envelope env;
  auto receive = [&] {
    while (!hub.receive(std::chrono::milliseconds(10000), in)) {
    }
    session.open(in.data(), in.size(), env);
  };
  receive();  // Hello
  v1::Envelope conf;
  conf.mutable_configure()->set_scene_yaml("run: {duration: 1}\ngrains: {}\n");
  conf.mutable_configure()->set_role("dem");
  session.stamp(conf);
  hub.send("dem", conf);
  receive();  // Configured
  const v1::GrainStates grains = make_grains(n);
  std::vector<double> times;
  std::size_t bytes = 0;
  for (int r = 0; r < reps; ++r) {
    auto t0 = Clock::now();
    v1::Envelope adv;
    auto* a = adv.mutable_advance();
    a->set_window(r);
    a->set_exchanges(1);
    a->set_steps(1);
    a->set_window_dt(1e-3);
    if (n) *a->mutable_inputs()->mutable_grains() = grains;
    session.stamp(adv);
    hub.send("dem", adv);
    receive();
    times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    bytes = in.size();
  }
  v1::Envelope bye;
  bye.mutable_shutdown();
  session.stamp(bye);
  hub.send("dem", bye);
  solver.join();
  return {median(times), bytes};
}

// Bare ZeroMQ: the same bytes out and back between a ROUTER and a DEALER thread.
double bare_exchange(const std::string& endpoint, std::size_t bytes, int reps) {
  zmq::context_t ctx;
  zmq::socket_t router(ctx, zmq::socket_type::router);
  router.bind(endpoint);
  const std::string ep = router.get(zmq::sockopt::last_endpoint);
  std::thread peer([&] {
    zmq::context_t c2;
    zmq::socket_t dealer(c2, zmq::socket_type::dealer);
    dealer.set(zmq::sockopt::routing_id, "dem");
    dealer.connect(ep);
    dealer.send(zmq::str_buffer("hi"));
    for (int r = 0; r < reps; ++r) {
      zmq::message_t m;
      (void)dealer.recv(m);
      dealer.send(m, zmq::send_flags::none);
    }
  });
  zmq::message_t id, hello;
  (void)router.recv(id);
  (void)router.recv(hello);
  std::vector<char> payload(bytes, 'x');
  std::vector<double> times;
  for (int r = 0; r < reps; ++r) {
    auto t0 = Clock::now();
    router.send(zmq::buffer("dem", 3), zmq::send_flags::sndmore);
    router.send(zmq::buffer(payload), zmq::send_flags::none);
    zmq::message_t rid, back;
    (void)router.recv(rid);
    (void)router.recv(back);
    times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  peer.join();
  return median(times);
}

}  // namespace

int main(int argc, char** argv) {
  dfb::run::keep_large_allocations_mapped();
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::string ipc = fmt::format("ipc:///tmp/dfb-bench-{}.sock", ::getpid());
  std::printf("%-24s %10s %12s %12s %12s %10s\n", "transport, grains", "bytes", "bare us",
              "protocol us", "added us", "ratio");
  for (const std::string& endpoint : {ipc, std::string("tcp://127.0.0.1:0")}) {
    for (std::size_t n : {std::size_t{0}, std::size_t{1000}, std::size_t{100000}}) {
      const int reps = quick ? 20 : (n == 0 ? 20000 : n == 1000 ? 5000 : 100);
      auto [proto_us, bytes] = protocol_exchange(endpoint, n, reps);
      const double bare_us = bare_exchange(endpoint, bytes, reps);
      std::printf("%-24s %10zu %12.1f %12.1f %12.1f %10.2f\n",
                  fmt::format("{} {}", endpoint.substr(0, 3), n).c_str(), bytes, bare_us, proto_us,
                  proto_us - bare_us, proto_us / bare_us);
    }
  }
  ::unlink(ipc.substr(6).c_str());
  return 0;
}

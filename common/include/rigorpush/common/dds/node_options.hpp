#pragma once
// Flags every rigorpush executable shares, and its logger.

#include "rigorpush/common/dds/participant.hpp"
#include "rigorpush/common/join_watch.hpp"
#include "rigorpush/common/peer_watch.hpp"
#include "rigorpush/common/traffic.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <string>

namespace rp::dds {

struct CommonFlags {
  int domain = 0;
  std::string transport = "shm";
  std::string discovery = "simple";
  std::string discovery_server;  ///< IPv4:PORT; empty: 127.0.0.1 and default_server_port(domain)
  std::string core_host = "127.0.0.1";  ///< with --discovery core: where the planner, physics and controller run
  std::string qos_file;
  std::string log_level = "info";
  double inject_loss = 0.0;
  double peer_timeout_s = 60.0;  ///< no controller within this: no run to join (PeerWatch)
  bool secure = false;            ///< DDS Security (authentication, access control, encryption)
  std::string certs;              ///< make_certs.sh's directory; empty: $RP_CERTS_DIR or build/certs
  double rejoin_after_s = -1.0;   ///< see join_watch(); -1: 10 s with --secure, else never

  void add_to(CLI::App& app) {
    app.add_option("--domain", domain, "DDS domain id (parallel runs use different ones)")
        ->check(CLI::Range(0, 232))
        ->capture_default_str();
    app.add_option("--transport", transport, "shm: shared memory (+ data-sharing); udp: all user data on UDPv4")
        ->check(CLI::IsMember({"shm", "udp"}))
        ->capture_default_str();
    app.add_option("--discovery", discovery,
                   "simple: every participant meets every other; server: each is a client of a Fast DDS "
                   "Discovery Server (see --discovery-server); core: unicast only, every participant meets "
                   "the planner, physics server and controller and no other (see --core-host)")
        ->check(CLI::IsMember({"simple", "server", "core"}))
        ->capture_default_str();
    app.add_option("--discovery-server", discovery_server,
                   "IPv4:PORT of the Discovery Server (default 127.0.0.1 and port 7000 + domain)")
        ->check([](const std::string& v) {
          try {
            parse_server_address(v);
            return std::string();
          } catch (const std::invalid_argument& e) {
            return std::string(e.what());
          }
        });
    app.add_option("--core-host", core_host,
                   "IPv4 address of the host of the planner, physics server and controller (--discovery core)")
        ->check([](const std::string& v) {
          return is_ipv4_quad(v) ? std::string() : "'" + v + "' is not a dotted IPv4 quad";
        })
        ->capture_default_str();
    app.add_option("--qos", qos_file,
                   "Fast DDS XML QoS profile file (default: $RP_QOS_FILE or config/rigorpush_qos.xml)");
    app.add_flag("--secure", secure,
                 "DDS Security: authenticate with this process's certificate, obey its signed permissions, "
                 "encrypt everything on the wire (files from launch_scripts/make_certs.sh, see --certs)");
    app.add_option("--certs", certs, "with --secure: make_certs.sh's directory (default: $RP_CERTS_DIR or build/certs)");
    app.add_option("--rejoin-after", rejoin_after_s,
                   "seconds after which a participant not linked to every peer is made again, then twice as long "
                   "(0: never; default: 10 with --secure, else never)")
        ->check(CLI::Range(0.0, 3600.0));
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}))
        ->capture_default_str();
    app.add_option("--inject-loss", inject_loss, "test aid: share of lockstep samples not sent, as on a lossy network")
        ->check(CLI::Range(0.0, 0.5))
        ->group("Testing");
  }

  /// `outlives_writers` and `participant_id`: see ParticipantOptions.
  ParticipantOptions participant(const std::string& name, bool outlives_writers, int participant_id = -1) const {
    ParticipantOptions o;
    o.participant_id = participant_id;
    o.domain = domain;
    o.transport = parse_transport(transport);
    o.discovery = parse_discovery(discovery);
    if (discovery_server.empty()) {
      o.server.port = default_server_port(domain);
    } else {
      o.server = parse_server_address(discovery_server);
    }
    o.core_host = core_host;
    o.name = name;
    o.qos_file = qos_file;
    o.inject_loss = inject_loss;
    o.outlives_writers = outlives_writers;
    if (secure) {
      o.certs_dir = resolve_certs_dir(certs);
      o.identity = name.rfind("rp_", 0) == 0 ? name.substr(3) : name;  // rp_robot_3: robot_3
    }
    return o;
  }

  /// --peer-timeout, for the nodes that wait for a run's controller.
  void add_peer_timeout_to(CLI::App& app) {
    app.add_option("--peer-timeout", peer_timeout_s,
                   "seconds to wait for the run's controller to appear before leaving (its leaving ends the wait "
                   "after 10 s)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
  }

  /// The wait bounds of a node whose peer is the run's controller.
  PeerWatchParams peer_watch() const {
    PeerWatchParams p;
    p.join_timeout_s = peer_timeout_s;
    return p;
  }

  /// When a node that others wait on makes its participant again (see
  /// join_watch.hpp): --rejoin-after, by default with --secure 10 s
  /// unlinked, then 20, 40 ...; else never.
  JoinWatchParams join_watch() const {
    JoinWatchParams p;
    p.rejoin_after_s = rejoin_after_s >= 0.0 ? rejoin_after_s : (secure ? 10.0 : 0.0);
    // A planner serving until stopped (--peer-timeout 0) waits the default join bound.
    p.give_up_s = peer_timeout_s > 0.0 ? peer_timeout_s : PeerWatchParams{}.join_timeout_s;
    return p;
  }

  /// One line per event: "[time] [node] [level] message" on stderr.
  void setup_logging(const std::string& node) const {
    spdlog::set_pattern("[%H:%M:%S.%e] [" + node + "] [%l] %v");
    spdlog::set_level(spdlog::level::from_str(log_level));
  }
};

}  // namespace rp::dds

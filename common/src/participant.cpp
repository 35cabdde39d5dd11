#include "rigorpush/common/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <thread>
#include <mutex>
#include <set>

#ifndef RP_DEFAULT_CERTS_DIR
#define RP_DEFAULT_CERTS_DIR "build/certs"
#endif

#ifndef RP_DEFAULT_QOS_FILE
#define RP_DEFAULT_QOS_FILE "config/rigorpush_qos.xml"
#endif

namespace rp::dds {

using eprosima::fastrtps::types::ReturnCode_t;

Transport parse_transport(const std::string& s) {
  if (s == "shm") return Transport::Shm;
  if (s == "udp") return Transport::Udp;
  throw std::invalid_argument("--transport: must be shm or udp, got '" + s + "'");
}

std::string to_string(Transport t) { return t == Transport::Shm ? "shm" : "udp"; }

Discovery parse_discovery(const std::string& s) {
  if (s == "simple") return Discovery::Simple;
  if (s == "server") return Discovery::Server;
  if (s == "core") return Discovery::Core;
  throw std::invalid_argument("--discovery: must be simple, server or core, got '" + s + "'");
}

std::string to_string(Discovery d) {
  switch (d) {
    case Discovery::Simple:
      return "simple";
    case Discovery::Server:
      return "server";
    case Discovery::Core:
      break;
  }
  return "core";
}

bool is_ipv4_quad(const std::string& ip) {
  int octets = 0;
  std::size_t at = 0;
  while (at <= ip.size()) {
    const auto dot = std::min(ip.find('.', at), ip.size());
    const std::string part = ip.substr(at, dot - at);
    if (part.empty() || part.size() > 3 || part.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(part) > 255) {
      return false;
    }
    ++octets;
    at = dot + 1;
  }
  return octets == 4;
}

ServerAddress parse_server_address(const std::string& s) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("--discovery-server: '" + s + "': " + why);
  };
  const auto colon = s.rfind(':');
  if (colon == std::string::npos) throw bad("expected IPv4:PORT");
  ServerAddress a;
  a.ip = s.substr(0, colon);
  if (!is_ipv4_quad(a.ip)) throw bad("the address is not a dotted IPv4 quad");
  const std::string port = s.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) {
    throw bad("the port is not a number");
  }
  a.port = std::stoi(port);
  if (a.port < 1 || a.port > 65535) throw bad("the port is outside 1..65535");
  return a;
}

int default_server_port(int domain) { return 7000 + domain; }

int participant_id_for(int domain, int robot_id) {
  constexpr int kNodeIds = 32;  // planner, physics, controller, tools, late joiners of their own
  const int id = kNodeIds + robot_id;
  return metatraffic_unicast_port(domain, id) + 1 <= 65535 ? id : -1;
}

int metatraffic_unicast_port(int domain, int participant_id) { return 7400 + 250 * domain + 10 + 2 * participant_id; }

void report_transport_failure(const char* action, const std::string& topic, const char* what) {
  static std::mutex mutex;
  static std::set<std::string> reported;
  std::lock_guard<std::mutex> lock(mutex);
  if (reported.insert(std::string(action) + " " + topic).second) {
    spdlog::warn("{} {} failed ({}); the sample is lost, later ones are tried again", action, topic, what);
  }
}

namespace {

std::string resolve_qos_file(const std::string& requested) {
  if (!requested.empty()) return requested;
  if (const char* env = std::getenv("RP_QOS_FILE"); env && *env) return env;
  return RP_DEFAULT_QOS_FILE;
}

// The XML must be loaded before the first participant's QoS is read, or its
// participant part is silently ignored (TOOLCHAIN.md). Once per process.
void load_profiles_once(const std::string& file) {
  static std::once_flag once;
  static std::string loaded;
  std::call_once(once, [&] {
    if (!std::filesystem::exists(file)) throw std::runtime_error(file + ": QoS profile file not found");
    if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(file + ": Fast DDS could not load this QoS profile file");
    }
    loaded = file;
  });
  if (loaded != file) throw std::runtime_error(file + ": a different QoS file (" + loaded + ") is already loaded");
}

// A client of the one Discovery Server of id 0 (fast-discovery-server -i 0):
// it meets the server only, by unicast, and the server tells it of the
// endpoints it must match.
void make_client(fdds::DomainParticipantQos& qos, const ServerAddress& server) {
  namespace rtps = eprosima::fastrtps::rtps;
  rtps::RemoteServerAttributes remote;
  if (!rtps::get_server_client_default_guidPrefix(0, remote.guidPrefix)) {
    throw std::runtime_error("Fast DDS has no default GUID prefix for Discovery Server 0");
  }
  rtps::Locator_t locator;
  rtps::IPLocator::setIPv4(locator, server.ip);
  locator.port = static_cast<uint32_t>(server.port);
  remote.metatrafficUnicastLocatorList.push_back(locator);
  auto& config = qos.wire_protocol().builtin.discovery_config;
  config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  config.m_DiscoveryServers.clear();
  config.m_DiscoveryServers.push_back(remote);
}

// Unicast only: metatraffic on this participant's well-known unicast port
// (any address, port 0: Fast DDS fills both in), no multicast, and the
// announcements sent to the core nodes' well-known ports. Fast DDS also
// announces to every participant it discovers, which is how a core node
// reaches the robots that announced themselves to it.
void make_core_peer(fdds::DomainParticipantQos& qos, int domain, const std::string& core_host) {
  namespace rtps = eprosima::fastrtps::rtps;
  auto& builtin = qos.wire_protocol().builtin;
  rtps::Locator_t any;
  any.kind = LOCATOR_KIND_UDPv4;
  any.port = 0;
  rtps::IPLocator::setIPv4(any, "0.0.0.0");
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(any);
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.initialPeersList.clear();
  for (int id : {kPlannerParticipantId, kPhysicsParticipantId, kControllerParticipantId}) {
    rtps::Locator_t peer;
    peer.kind = LOCATOR_KIND_UDPv4;
    rtps::IPLocator::setIPv4(peer, core_host);
    peer.port = static_cast<uint32_t>(metatraffic_unicast_port(domain, id));
    builtin.initialPeersList.push_back(peer);
  }
}

WriterGuid to_writer_guid(const eprosima::fastrtps::rtps::GUID_t& g) {
  WriterGuid out{};
  std::copy(g.guidPrefix.value, g.guidPrefix.value + 12, out.begin());
  std::copy(g.entityId.value, g.entityId.value + 4, out.begin() + 12);
  return out;
}

}  // namespace

std::string resolve_certs_dir(const std::string& requested) {
  if (!requested.empty()) return requested;
  if (const char* env = std::getenv("RP_CERTS_DIR"); env && *env) return env;
  return RP_DEFAULT_CERTS_DIR;
}

std::vector<std::pair<std::string, std::string>> security_properties(const std::string& certs_dir,
                                                                      const std::string& identity) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(certs_dir);
  const auto file = [&](const fs::path& rel) {
    const fs::path f = dir / rel;
    if (!fs::exists(f)) {
      throw std::runtime_error("--certs " + certs_dir + ": " + rel.string() +
                               " not found (create it with launch_scripts/make_certs.sh --dir " + certs_dir + ")");
    }
    return "file://" + f.string();
  };
  if (identity.empty()) throw std::runtime_error("--secure: this process has no identity");
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
  const std::string acl = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {pki + "identity_ca", file("ca.pem")},
          {pki + "identity_certificate", file(fs::path(identity) / "cert.pem")},
          {pki + "private_key", file(fs::path(identity) / "key.pem")},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {acl + "permissions_ca", file("ca.pem")},
          {acl + "governance", file("governance.p7s")},
          {acl + "permissions", file(fs::path(identity) / "permissions.p7s")},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

// Learns the partitions of every remote writer, for sender().
class Participant::DiscoveryListener : public fdds::DomainParticipantListener {
 public:
  explicit DiscoveryListener(WriterRobots& robots) : robots_(robots) {}
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    const WriterGuid guid = to_writer_guid(info.info.guid());
    if (info.status == Info::REMOVED_WRITER) {
      robots_.on_removed(guid);
    } else {
      robots_.on_discovered(guid, info.info.m_qos.m_partition.names());
    }
  }

 private:
  WriterRobots& robots_;
};

Participant::Participant(const ParticipantOptions& opts)
    : listener_(std::make_unique<DiscoveryListener>(writer_robots_)),
      transport_(opts.transport),
      secure_(!opts.certs_dir.empty()),
      inject_loss_(opts.inject_loss),
      outlives_writers_(opts.outlives_writers) {
  for (char c : opts.name) loss_state_ = (loss_state_ ^ static_cast<unsigned char>(c)) * 0x100000001B3ull;
  load_profiles_once(resolve_qos_file(opts.qos_file));
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string profile = opts.transport == Transport::Udp ? "rp_participant_udp"
                              : opts.robot                   ? "rp_participant_shm_robot"
                                                             : "rp_participant_shm";
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("QoS profile '" + profile + "' missing from the QoS file");
  }
  qos.name(opts.name);
  if (opts.discovery == Discovery::Server) make_client(qos, opts.server);
  if (opts.discovery == Discovery::Core) make_core_peer(qos, opts.domain, opts.core_host);
  qos.wire_protocol().participant_id = opts.participant_id;
  if (secure_) {
    if (const char* dir = std::getenv("RP_SECURITY_LOG_DIR"); dir && *dir) {
      qos.properties().properties().emplace_back("dds.sec.log.plugin", "builtin.DDS_LogTopic");
      qos.properties().properties().emplace_back("dds.sec.log.builtin.DDS_LogTopic.logging_level", "DEBUG_LEVEL");
      qos.properties().properties().emplace_back("dds.sec.log.builtin.DDS_LogTopic.log_file",
                                                 std::string(dir) + "/security_" + opts.identity + ".log");
    }
    for (const auto& [name, value] : security_properties(opts.certs_dir, opts.identity)) {
      qos.properties().properties().emplace_back(name, value);
    }
  }
  // Discovery callbacks only: no status of this listener's mask, so every
  // entity's own status stays with its own condition.
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(opts.domain), qos, listener_.get(),
                                             fdds::StatusMask::none());
  if (!participant_) {
    throw std::runtime_error("cannot create DDS participant on domain " + std::to_string(opts.domain) +
                             (secure_ ? " with identity '" + opts.identity + "' from " + opts.certs_dir +
                                            " (its certificate, key, permissions or the governance was refused)"
                                      : std::string()));
  }
  publisher();
  subscriber();
}

fdds::Publisher* Participant::publisher(const std::string& partition) {
  if (auto it = publishers_.find(partition); it != publishers_.end()) return it->second;
  fdds::PublisherQos q = participant_->get_default_publisher_qos();
  if (!partition.empty()) q.partition().push_back(partition.c_str());
  fdds::Publisher* pub = participant_->create_publisher(q);
  if (!pub) throw std::runtime_error("cannot create a DDS publisher in partition '" + partition + "'");
  return publishers_[partition] = pub;
}

fdds::Subscriber* Participant::subscriber(const std::string& partition) {
  if (auto it = subscribers_.find(partition); it != subscribers_.end()) return it->second;
  fdds::SubscriberQos q = participant_->get_default_subscriber_qos();
  if (!partition.empty()) q.partition().push_back(partition.c_str());
  fdds::Subscriber* sub = participant_->create_subscriber(q);
  if (!sub) throw std::runtime_error("cannot create a DDS subscriber in partition '" + partition + "'");
  return subscribers_[partition] = sub;
}

SenderVerdict Participant::sender(const fdds::SampleInfo& info, std::uint16_t id) const {
  return writer_robots_.check(to_writer_guid(eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle)), id);
}

std::string not_permitted_hint(const Participant& p) {
  return p.secure() ? " (not permitted by this identity's permissions, or refused by the governance)" : "";
}

bool Participant::lose_sample() {
  if (inject_loss_ <= 0.0) return false;
  std::lock_guard<std::mutex> lock(loss_mutex_);
  loss_state_ ^= loss_state_ << 13;  // xorshift64: cheap, reproducible per process
  loss_state_ ^= loss_state_ >> 7;
  loss_state_ ^= loss_state_ << 17;
  return static_cast<double>(loss_state_ >> 11) * 0x1.0p-53 < inject_loss_;
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::create_topic(const std::string& name, fdds::TypeSupport type) {
  type.register_type(participant_);
  fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw std::runtime_error("cannot create topic " + name);
  topics_[name] = t;
  return t;
}

std::string qos_profile_name(Qos qos, bool writer, Transport transport, bool outlives_writers, bool secure) {
  std::string base;
  switch (qos) {
    case Qos::Lockstep:
      base = "lockstep";
      break;
    case Qos::LockstepKeyed:
      base = "lockstep_keyed";
      break;
    case Qos::Step:
      base = "step";
      break;
    case Qos::Latched:
      base = "latched";
      break;
    case Qos::Collect:
      base = writer ? "latched" : "collect";
      break;
    case Qos::Record:
      base = writer ? "lockstep" : "record";
      break;
  }
  // A reliable writer never shares: its heartbeats re-notify data-sharing
  // readers from Fast DDS's event thread, and a reader's process that died
  // holding its notification lock makes that notify throw there, out of any
  // catch of ours (the controller aborted so in CI's chaos test). Its
  // topics are a sample per second or rarer; the per-step ones are
  // best-effort and written only from our threads (Writer::write).
  const bool reliable_writer = writer && (qos == Qos::Step || qos == Qos::Latched || qos == Qos::Collect);
  const bool sharing =
      transport == Transport::Shm && !secure && !reliable_writer && (writer || !outlives_writers);
  return std::string("rp_") + (writer ? "writer_" : "reader_") + base + (sharing ? "" : "_no_sharing");
}

std::string Participant::profile(Qos qos, bool writer) const {
  return qos_profile_name(qos, writer, transport_, outlives_writers_, secure_);
}

fdds::DataWriter* create_writer(Participant& p, fdds::Topic* topic, Qos qos, const std::string& partition,
                                bool sharing_off) {
  fdds::DataWriterQos wq;
  std::string name = p.profile(qos, true);
  const std::string off = "_no_sharing";
  if (sharing_off && !name.ends_with(off)) name += off;
  fdds::Publisher* pub = p.publisher(partition);
  if (pub->get_datawriter_qos_from_profile(name, wq) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("QoS profile '" + name + "' missing from the QoS file");
  }
  return pub->create_datawriter(topic, wq);
}

fdds::DataReader* create_reader(Participant& p, fdds::Topic* topic, Qos qos, const std::string& partition) {
  fdds::DataReaderQos rq;
  const std::string name = p.profile(qos, false);
  fdds::Subscriber* sub = p.subscriber(partition);
  if (sub->get_datareader_qos_from_profile(name, rq) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("QoS profile '" + name + "' missing from the QoS file");
  }
  return sub->create_datareader(topic, rq);
}

fdds::DataWriter* remake_without_sharing(Participant& p, fdds::DataWriter* w, Qos qos, const std::string& partition) {
  if (w->get_qos().data_sharing().kind() == fdds::DataSharingKind::OFF) return nullptr;
  fdds::Topic* topic = w->get_topic();
  spdlog::warn("{}: a reader's process died holding its data-sharing lock; this writer goes on without "
               "data-sharing",
               topic->get_name());
  p.remove(w);
  return create_writer(p, topic, qos, partition, true);
}

void delete_writer(Participant& p, fdds::DataWriter* w) { p.remove(w); }
void delete_reader(Participant& p, fdds::DataReader* r) { p.remove(r); }

void Participant::remove(fdds::DataWriter* w) {
  for (auto& [partition, pub] : publishers_) {
    if (pub == w->get_publisher()) pub->delete_datawriter(w);
  }
}

void Participant::remove(fdds::DataReader* r) {
  r->delete_contained_entities();
  for (auto& [partition, sub] : subscribers_) {
    if (sub == r->get_subscriber()) sub->delete_datareader(r);
  }
}

Waiter::Waiter() { waitset_.attach_condition(guard_); }

Waiter::~Waiter() {
  for (auto* r : readers_) waitset_.detach_condition(r->get_statuscondition());
  waitset_.detach_condition(guard_);
}

void Waiter::detach_all() {
  for (auto* r : readers_) waitset_.detach_condition(r->get_statuscondition());
  readers_.clear();
}

void Waiter::attach_reader(fdds::DataReader* r) {
  r->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  waitset_.attach_condition(r->get_statuscondition());
  readers_.push_back(r);
}

bool Waiter::wait(std::chrono::microseconds timeout) {
  if (stopped()) return false;
  fdds::ConditionSeq active;
  const auto us = timeout.count();
  eprosima::fastrtps::Duration_t d(static_cast<int32_t>(us / 1000000), static_cast<uint32_t>((us % 1000000) * 1000));
  waitset_.wait(active, d);
  return !stopped();
}

void Waiter::stop() { guard_.set_trigger_value(true); }

bool Waiter::stopped() const { return guard_.get_trigger_value(); }

bool wait_until(const std::function<bool()>& done, std::chrono::duration<double> timeout, Waiter& waiter) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout);
  while (!done() && std::chrono::steady_clock::now() < end && !waiter.stopped()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

}  // namespace rp::dds

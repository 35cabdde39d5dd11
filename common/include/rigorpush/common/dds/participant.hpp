#pragma once
// The DDS glue every rigorpush node uses: one participant per process built
// from the XML QoS profile, RAII typed writers and readers, a WaitSet that a
// guard condition wakes for shutdown, and per-topic accounting of the
// serialized bytes each writer sends.

#include "rigorpush/common/sender_check.hpp"
#include "rigorpush/common/traffic.hpp"

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rp::dds {

namespace fdds = eprosima::fastdds::dds;

enum class Transport { Shm, Udp };

/// Parses "shm" or "udp"; throws std::invalid_argument otherwise.
Transport parse_transport(const std::string& s);
std::string to_string(Transport t);

/// QoS roles, each an XML profile in config/rigorpush_qos.xml (with a
/// "_no_sharing" twin that turns data-sharing off).
enum class Qos {
  Lockstep,       ///< the barrier's per-step traffic: best-effort, repaired by the protocol
  LockstepKeyed,  ///< the same on many-to-one keyed topics (commands, requests)
  Step,           ///< other per-step traffic: reliable, volatile, keep-last
  Latched,        ///< state that late joiners need: reliable, transient-local, keep-last 1
  Collect,        ///< reader of one latched sample from each of many writers (reports)
  /// A tool's reader of the per-step best-effort topics (rp_record, rp_view):
  /// a deep history (1024 per instance), so a reader that is not in the
  /// lockstep and falls behind for a moment loses nothing.
  Record,
};

/// The XML profile of a role: "rp_<writer|reader>_<role>", with
/// "_no_sharing" where data-sharing is off (the udp transport, and the readers
/// of a node that outlives its writers; see ParticipantOptions).
/// `secure`: a DDS Security participant, whose endpoints never share data.
std::string qos_profile_name(Qos qos, bool writer, Transport transport, bool outlives_writers, bool secure = false);

/// How participants find each other: Simple (every participant meets every
/// other, by multicast), Server (each is a client of one Fast DDS
/// Discovery Server and meets only the server; endpoints still match and
/// then talk directly) or Core (no multicast: every participant announces
/// itself by unicast to the core nodes' well-known ports, and a core node
/// answers whoever announced itself, so a robot meets the planner, the
/// physics server and the controller, the only participants it talks to,
/// and never another robot).
enum class Discovery { Simple, Server, Core };

/// Participant ids of the core nodes: fixed, so that their well-known
/// metatraffic ports are known to every participant beforehand.
inline constexpr int kPlannerParticipantId = 0;
inline constexpr int kPhysicsParticipantId = 1;
inline constexpr int kControllerParticipantId = 2;

/// Parses "simple", "server" or "core"; throws std::invalid_argument otherwise.
Discovery parse_discovery(const std::string& s);
std::string to_string(Discovery d);

/// A Discovery Server's UDPv4 address.
struct ServerAddress {
  std::string ip = "127.0.0.1";
  int port = 11811;  ///< UDP port
};

/// True for a dotted IPv4 quad ("10.201.3.1"), each part 0..255.
bool is_ipv4_quad(const std::string& ip);

/// Parses "IPv4:PORT" (a dotted quad and a port 1..65535); throws
/// std::invalid_argument naming what is wrong.
ServerAddress parse_server_address(const std::string& s);

/// The Discovery Server port a run on `domain` uses unless told otherwise,
/// 7000 + domain: below every port of Fast DDS's well-known scheme (7400 +
/// 250 * domain onwards, which a crowd of participants on one domain runs
/// past into the next domain's range) and one per domain, so parallel runs
/// never share a server.
int default_server_port(int domain);

/// The participant id of robot `robot_id` on `domain`: past the ids the
/// other nodes and tools take (Fast DDS numbers those from 0), so a robot's
/// ports are its own from the first try; -1 (Fast DDS's choice) where the
/// ports (7400 + 250 * domain + 11 + 2 * id) would pass 65535. Each process
/// left to choose tries the ids from 0 up until it finds free ports, and
/// the n-th of n robots started together tried n: their start-up cost
/// grew with the team (67 / 80 / 105 ms of CPU each at 48 / 96 / 192).
int participant_id_for(int domain, int robot_id);

/// Fast DDS's well-known metatraffic unicast port of participant `id` on
/// `domain` (7400 + 250 * domain + 10 + 2 * id); its user unicast port is
/// the next one.
int metatraffic_unicast_port(int domain, int participant_id);

struct ParticipantOptions {
  int domain = 0;
  Transport transport = Transport::Shm;
  Discovery discovery = Discovery::Simple;
  ServerAddress server;  ///< the Discovery Server, with Discovery::Server
  std::string core_host = "127.0.0.1";  ///< IPv4 of the core nodes, with Discovery::Core
  /// Fast DDS participant id, which numbers the participant's ports; -1:
  /// Fast DDS's own, the first whose ports are free (see participant_id_for).
  int participant_id = -1;
  std::string name = "rigorpush";
  std::string qos_file;  ///< empty: $RP_QOS_FILE, else the repository's config/rigorpush_qos.xml
  /// Test aid: share of lockstep samples silently not sent, as a lossy
  /// network would, to exercise the protocol's repair. 0 in real runs.
  double inject_loss = 0.0;
  /// True for a node that must outlive any writer it reads from (controller,
  /// physics server, planner): its readers turn data-sharing off. A writer
  /// killed while notifying a data-sharing reader leaves a mutex in the
  /// reader's segment locked, and Fast DDS 2.9 then aborts the reader's
  /// process; the SHM transport used instead rebuilds such a port.
  bool outlives_writers = false;
  /// A robot's participant: with shm, a small transport segment
  /// (rp_participant_shm_robot), for it sends a few small samples a step.
  bool robot = false;
  /// DDS Security: the directory make_certs.sh wrote; empty: no security.
  /// The participant authenticates as `identity` (its certificate, key and
  /// permissions are in certs_dir/identity/), and data-sharing is off, for
  /// it would hand samples over outside the security plugins.
  std::string certs_dir;
  std::string identity;  ///< "physics", "robot_3", ...: see make_certs.sh
};

/// The certificate directory of a --secure process: `requested`, else
/// $RP_CERTS_DIR, else the build tree's certs/.
std::string resolve_certs_dir(const std::string& requested);

/// The security properties of a participant authenticating as `identity`
/// with the files under `certs_dir` (see make_certs.sh); throws
/// std::runtime_error naming the first file that is missing.
std::vector<std::pair<std::string, std::string>> security_properties(const std::string& certs_dir,
                                                                      const std::string& identity);

class Participant;

/// Traffic class of writers whose bytes are tooling, not system traffic.
inline constexpr const char* kUncounted = "(uncounted)";

template <typename T>
struct PubSubOf;  // specialised in messages.hpp

/// A typed DataWriter owned for its lifetime; counts bytes of every write.
template <typename T>
class Writer {
 public:
  Writer() = default;
  /// `partition`: the DDS partition of the writer ("": the default one).
  Writer(Participant& p, const std::string& topic, Qos qos, const std::string& traffic_class = "",
         const std::string& partition = "");
  Writer(Writer&& o) noexcept { *this = std::move(o); }
  Writer& operator=(Writer&& o) noexcept {
    if (this != &o) {
      reset();
      std::swap(participant_, o.participant_);
      std::swap(writer_, o.writer_);
      std::swap(type_, o.type_);
      std::swap(lossy_, o.lossy_);
      std::swap(qos_, o.qos_);
      traffic_class_ = std::move(o.traffic_class_);
      partition_ = std::move(o.partition_);
    }
    return *this;
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer() { reset(); }

  /// Writes one sample; returns false if Fast DDS refused it or threw.
  bool write(const T& sample);
  /// Number of matched readers.
  int matched() const;
  /// Blocks until every matched reliable reader acknowledged all samples.
  bool wait_for_acks(std::chrono::milliseconds timeout);
  bool valid() const { return writer_ != nullptr; }
  void reset();

 private:
  Participant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::TopicDataType* type_ = nullptr;
  std::string traffic_class_;
  bool lossy_ = false;  ///< a lockstep writer: subject to injected loss
  Qos qos_ = Qos::Latched;
  std::string partition_;
};

/// A typed DataReader owned for its lifetime.
/// One writer per robot on a per-robot topic (`topic(id)`), each made on
/// first use, all counted in one traffic class.
template <typename T>
class PerRobotWriters {
 public:
  using TopicOf = std::string (*)(std::uint16_t);
  PerRobotWriters(Participant& p, TopicOf topic, Qos qos, std::string traffic_class)
      : participant_(p), topic_(topic), qos_(qos), traffic_class_(std::move(traffic_class)) {}

  Writer<T>& operator[](std::uint16_t id) {
    auto it = writers_.find(id);
    if (it == writers_.end()) it = writers_.emplace(id, Writer<T>(participant_, topic_(id), qos_, traffic_class_)).first;
    return it->second;
  }
  /// A writer already made (std::out_of_range otherwise).
  const Writer<T>& at(std::uint16_t id) const { return writers_.at(id); }


 private:
  Participant& participant_;
  TopicOf topic_;
  Qos qos_;
  std::string traffic_class_;
  std::map<std::uint16_t, Writer<T>> writers_;
};

template <typename T>
class Reader {
 public:
  Reader() = default;
  /// `partition`: the DDS partition of the reader ("": the default one;
  /// a pattern such as "robot_*" reads every matching partition).
  Reader(Participant& p, const std::string& topic, Qos qos, const std::string& partition = "");
  Reader(Reader&& o) noexcept { *this = std::move(o); }
  Reader& operator=(Reader&& o) noexcept {
    if (this != &o) {
      reset();
      std::swap(participant_, o.participant_);
      std::swap(reader_, o.reader_);
    }
    return *this;
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  ~Reader() { reset(); }

  /// Takes the next valid sample; false when none is left.
  bool take(T& out) {
    fdds::SampleInfo info;
    return take(out, info);
  }
  /// The same, with the sample's info (source timestamp, writer).
  bool take(T& out, fdds::SampleInfo& info);
  int matched() const;
  fdds::DataReader* get() const { return reader_; }
  void reset();

 private:
  Participant* participant_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& opts);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  fdds::DomainParticipant* get() const { return participant_; }
  /// The publisher (subscriber) of a partition, made on first use.
  fdds::Publisher* publisher(const std::string& partition = "");
  fdds::Subscriber* subscriber(const std::string& partition = "");
  Transport transport() const { return transport_; }
  bool secure() const { return secure_; }

  /// Deletes an endpoint made through this participant.
  void remove(fdds::DataWriter* w);
  void remove(fdds::DataReader* r);

  /// Whether the writer of a sample (its SampleInfo) speaks for robot `id`:
  /// see sender_check.hpp.
  SenderVerdict sender(const fdds::SampleInfo& info, std::uint16_t id) const;

  /// Finds or creates the topic, registering the type on first use.
  template <typename T>
  fdds::Topic* topic(const std::string& name) {
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    return create_topic(name, fdds::TypeSupport(new typename PubSubOf<T>::type()));
  }
  /// XML profile name for a role on this participant's transport (and, for a
  /// reader, whether the node outlives its writers).
  std::string profile(Qos qos, bool writer) const;

  TrafficCounter& traffic() { return traffic_; }
  const TrafficCounter& traffic() const { return traffic_; }
  /// True if the injected loss swallows this sample (see ParticipantOptions).
  bool lose_sample();

 private:
  fdds::Topic* create_topic(const std::string& name, fdds::TypeSupport type);

  class DiscoveryListener;

  std::unique_ptr<DiscoveryListener> listener_;  // outlives participant_ (deleted first)
  fdds::DomainParticipant* participant_ = nullptr;
  std::map<std::string, fdds::Publisher*> publishers_;
  std::map<std::string, fdds::Subscriber*> subscribers_;
  Transport transport_;
  bool secure_ = false;
  WriterRobots writer_robots_;
  std::map<std::string, fdds::Topic*> topics_;
  TrafficCounter traffic_;
  double inject_loss_ = 0.0;
  bool outlives_writers_ = false;
  std::uint64_t loss_state_ = 0x9E3779B97F4A7C15ull;
  std::mutex loss_mutex_;
};

/// Blocks the calling thread until one of the attached readers has data, the
/// timeout passes, or stop() is called. One per node main loop.
class Waiter {
 public:
  Waiter();
  ~Waiter();
  template <typename T>
  void attach(const Reader<T>& r) {
    attach_reader(r.get());
  }
  void attach_reader(fdds::DataReader* r);
  /// Detaches every reader (before they are deleted).
  void detach_all();
  /// Returns false once stop() was called.
  bool wait(std::chrono::microseconds timeout);
  /// Thread- and signal-thread-safe: wakes wait() for good.
  void stop();
  bool stopped() const;

 private:
  fdds::WaitSet waitset_;
  fdds::GuardCondition guard_;
  std::vector<fdds::DataReader*> readers_;
};

/// Makes a node's link (its participant and endpoints, one struct) again,
/// whole: a new participant, with a new GUID, authenticates afresh
/// (join_watch.hpp). The waiter lets go of the old readers before they go;
/// the caller attaches the new ones.
template <typename Link, typename... Args>
void remake_link(Waiter& waiter, std::unique_ptr<Link>& link, const Args&... args) {
  waiter.detach_all();
  link.reset();  // the old participant leaves before the new one comes
  link = std::make_unique<Link>(args...);
}

/// Waits in 5-ms slices until `done()` holds, `timeout` passes or the
/// waiter is stopped; returns done(). For waits on matching (a robot's
/// first readers), which no condition signals.
bool wait_until(const std::function<bool()>& done, std::chrono::duration<double> timeout, Waiter& waiter);

// ---- implementation of the templates ------------------------------------

fdds::DataWriter* create_writer(Participant& p, fdds::Topic* topic, Qos qos, const std::string& partition,
                                bool sharing_off = false);
/// `w` made again without data-sharing (and deleted), or nullptr if it had
/// none. For a write that threw: see Writer::write.
fdds::DataWriter* remake_without_sharing(Participant& p, fdds::DataWriter* w, Qos qos, const std::string& partition);
fdds::DataReader* create_reader(Participant& p, fdds::Topic* topic, Qos qos, const std::string& partition);
void delete_writer(Participant& p, fdds::DataWriter* w);
/// ": not permitted by ... permissions" on a secure participant, else "".
std::string not_permitted_hint(const Participant& p);
void delete_reader(Participant& p, fdds::DataReader* r);

template <typename T>
Writer<T>::Writer(Participant& p, const std::string& topic, Qos qos, const std::string& traffic_class,
                  const std::string& partition)
    : participant_(&p),
      traffic_class_(traffic_class.empty() ? topic : traffic_class),
      lossy_(qos == Qos::Lockstep || qos == Qos::LockstepKeyed),
      qos_(qos),
      partition_(partition) {
  fdds::Topic* t = p.template topic<T>(topic);
  writer_ = create_writer(p, t, qos, partition);
  if (!writer_) throw std::runtime_error("cannot create DataWriter on " + topic + not_permitted_hint(p));
  type_ = p.get()->find_type(t->get_type_name()).get();
}

/// Logs, once per action and topic, that a write or take threw instead of
/// returning.
void report_transport_failure(const char* action, const std::string& topic, const char* what);

template <typename T>
bool Writer<T>::write(const T& sample) {
  const uint32_t bytes = type_->getSerializedSizeProvider(const_cast<T*>(&sample))();
  if (!(lossy_ && participant_->lose_sample())) {
    // Fast DDS 2.9 throws when a reader's process died holding an
    // interprocess lock the write takes (a robot SIGKILLed inside its
    // data-sharing notification lock): that sample is lost, as on a lossy
    // wire, and the lockstep protocol re-sends what matters. Every later
    // write would wait out the 1-s lock timeout again until the dead
    // reader's lease ends, so a data-sharing writer is made again without
    // data-sharing, and tries the sample once more.
    try {
      if (!writer_->write(const_cast<T*>(&sample))) return false;
    } catch (const std::exception& e) {
      report_transport_failure("writing", traffic_class_, e.what());
      fdds::DataWriter* again = remake_without_sharing(*participant_, writer_, qos_, partition_);
      if (!again) return false;
      writer_ = again;
      try {
        if (!writer_->write(const_cast<T*>(&sample))) return false;
      } catch (const std::exception&) {
        return false;
      }
    }
  }
  if (traffic_class_ != kUncounted) participant_->traffic().add(traffic_class_, bytes);
  return true;
}

template <typename T>
bool Writer<T>::wait_for_acks(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count();
  const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(ms / 1000), static_cast<uint32_t>((ms % 1000) * 1000000));
  return writer_->wait_for_acknowledgments(d) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

template <typename T>
int Writer<T>::matched() const {
  fdds::PublicationMatchedStatus st;
  writer_->get_publication_matched_status(st);
  return st.current_count;
}

template <typename T>
void Writer<T>::reset() {
  if (writer_ && participant_) delete_writer(*participant_, writer_);
  writer_ = nullptr;
}

template <typename T>
Reader<T>::Reader(Participant& p, const std::string& topic, Qos qos, const std::string& partition)
    : participant_(&p) {
  fdds::Topic* t = p.template topic<T>(topic);
  reader_ = create_reader(p, t, qos, partition);
  if (!reader_) throw std::runtime_error("cannot create DataReader on " + topic + not_permitted_hint(p));
}

template <typename T>
bool Reader<T>::take(T& out, fdds::SampleInfo& info) {
  // The same shared-memory failure can surface on a take (a writer SIGKILLed
  // while holding a segment's lock): nothing more is read this time, and the
  // node goes on with its lockstep.
  try {
    while (reader_->take_next_sample(&out, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
  } catch (const std::exception& e) {
    report_transport_failure("taking", reader_->get_topicdescription()->get_name(), e.what());
  }
  return false;
}

template <typename T>
int Reader<T>::matched() const {
  fdds::SubscriptionMatchedStatus st;
  reader_->get_subscription_matched_status(st);
  return st.current_count;
}

template <typename T>
void Reader<T>::reset() {
  if (reader_ && participant_) delete_reader(*participant_, reader_);
  reader_ = nullptr;
}

}  // namespace rp::dds

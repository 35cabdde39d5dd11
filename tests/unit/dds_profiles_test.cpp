// The QoS roles against the XML file every node loads: each profile name the
// code can ask for exists, and data-sharing is off exactly where a node must
// survive a writer that dies (and everywhere on udp). No participant is made.
#include "rigorpush/common/dds/participant.hpp"

#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/core/policy/QosPolicies.hpp>

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace {

using rp::dds::Qos;
using rp::dds::Transport;
namespace xml = eprosima::fastrtps::xmlparser;
using eprosima::fastdds::dds::DataSharingKind;

constexpr Qos kRoles[] = {Qos::Lockstep, Qos::LockstepKeyed, Qos::Step, Qos::Latched, Qos::Collect, Qos::Record};

class QosProfiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(xml::XMLProfileManager::loadXMLFile(RP_SOURCE_DIR "/config/rigorpush_qos.xml"), xml::XMLP_ret::XML_OK);
  }

  /// The data-sharing kind of the profile, or nullopt if it is missing.
  static std::optional<DataSharingKind> sharing(const std::string& profile, bool writer) {
    if (writer) {
      eprosima::fastrtps::PublisherAttributes a;
      if (xml::XMLProfileManager::fillPublisherAttributes(profile, a, false) != xml::XMLP_ret::XML_OK) return {};
      return a.qos.data_sharing.kind();
    }
    eprosima::fastrtps::SubscriberAttributes a;
    if (xml::XMLProfileManager::fillSubscriberAttributes(profile, a, false) != xml::XMLP_ret::XML_OK) return {};
    return a.qos.data_sharing.kind();
  }
};

/// Calls f(name, writer, transport, outlives_writers) for every profile name
/// the code can ask for.
template <typename F>
void for_each_profile(F f) {
  for (Qos role : kRoles) {
    for (bool writer : {true, false}) {
      for (Transport t : {Transport::Shm, Transport::Udp}) {
        for (bool outlives : {true, false})
          f(rp::dds::qos_profile_name(role, writer, t, outlives), writer, t, outlives);
      }
    }
  }
}

TEST_F(QosProfiles, EveryRoleHasAProfileOnEveryTransportForEveryKindOfNode) {
  for_each_profile([](const std::string& name, bool writer, Transport, bool) {
    EXPECT_TRUE(sharing(name, writer).has_value()) << name << " is not in config/rigorpush_qos.xml";
  });
}

bool reliable(Qos role) { return role == Qos::Step || role == Qos::Latched || role == Qos::Collect; }

TEST_F(QosProfiles, DataSharingIsOffOnUdpForReliableWritersAndForTheReadersOfNodesThatOutliveTheirWriters) {
  for (Qos role : kRoles) {
    for (Transport t : {Transport::Shm, Transport::Udp}) {
      for (bool outlives : {true, false}) {
        const std::string name = rp::dds::qos_profile_name(role, true, t, outlives);
        const auto kind = sharing(name, true);
        ASSERT_TRUE(kind.has_value()) << name;
        EXPECT_EQ(*kind == DataSharingKind::OFF, t == Transport::Udp || reliable(role)) << name;
      }
    }
  }
  for_each_profile([](const std::string& name, bool writer, Transport t, bool outlives) {
    if (writer) return;
    const bool expect_sharing = t == Transport::Shm && !outlives;
    const auto kind = sharing(name, writer);
    ASSERT_TRUE(kind.has_value()) << name;
    EXPECT_EQ(*kind == DataSharingKind::OFF, !expect_sharing) << name;
  });
}

TEST_F(QosProfiles, ARobotKeepsDataSharingButTheControllerDoesNot) {
  // The names the nodes really use: robots read the world with sharing, the
  // controller reads it without (the killed-physics-server case).
  EXPECT_EQ(rp::dds::qos_profile_name(Qos::Lockstep, false, Transport::Shm, false), "rp_reader_lockstep");
  EXPECT_EQ(rp::dds::qos_profile_name(Qos::Lockstep, false, Transport::Shm, true), "rp_reader_lockstep_no_sharing");
  EXPECT_EQ(rp::dds::qos_profile_name(Qos::Lockstep, true, Transport::Shm, true), "rp_writer_lockstep");
  EXPECT_EQ(rp::dds::qos_profile_name(Qos::Collect, true, Transport::Udp, false), "rp_writer_latched_no_sharing");
}

}  // namespace

namespace {

using rp::dds::Discovery;

TEST(DiscoveryOptions, ParsesTheThreeModesAndRefusesOthers) {
  EXPECT_EQ(rp::dds::parse_discovery("simple"), Discovery::Simple);
  EXPECT_EQ(rp::dds::parse_discovery("server"), Discovery::Server);
  EXPECT_EQ(rp::dds::to_string(Discovery::Server), "server");
  EXPECT_EQ(rp::dds::parse_discovery("core"), Discovery::Core);
  EXPECT_EQ(rp::dds::to_string(Discovery::Core), "core");
  EXPECT_THROW(rp::dds::parse_discovery("Server"), std::invalid_argument);
  EXPECT_THROW(rp::dds::parse_discovery(""), std::invalid_argument);
}

TEST(DiscoveryOptions, ParsesAServerAddressAndNamesWhatIsWrong) {
  const rp::dds::ServerAddress a = rp::dds::parse_server_address("10.0.3.1:7093");
  EXPECT_EQ(a.ip, "10.0.3.1");
  EXPECT_EQ(a.port, 7093);
  const auto why = [](const std::string& s) {
    try {
      rp::dds::parse_server_address(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(why("127.0.0.1").find("expected IPv4:PORT"), std::string::npos);
  EXPECT_NE(why("localhost:7000").find("not a dotted IPv4 quad"), std::string::npos);
  EXPECT_NE(why("1.2.3:7000").find("not a dotted IPv4 quad"), std::string::npos);
  EXPECT_NE(why("1.2.3.256:7000").find("not a dotted IPv4 quad"), std::string::npos);
  EXPECT_NE(why("1.2.3.4.5:7000").find("not a dotted IPv4 quad"), std::string::npos);
  EXPECT_NE(why("1.2.3.4:").find("port is not a number"), std::string::npos);
  EXPECT_NE(why("1.2.3.4:7a").find("port is not a number"), std::string::npos);
  EXPECT_NE(why("1.2.3.4:0").find("outside 1..65535"), std::string::npos);
  EXPECT_NE(why("1.2.3.4:65536").find("outside 1..65535"), std::string::npos);
  EXPECT_NE(why("1.2.3.4:7000").find("accepted"), std::string::npos);
}

TEST(DiscoveryOptions, EachDomainHasItsOwnServerPortBelowTheWellKnownPorts) {
  // Fast DDS's well-known ports start at 7400 + 250 * domain; domains run
  // 0..232 (CommonFlags).
  EXPECT_EQ(rp::dds::default_server_port(0), 7000);
  EXPECT_LT(rp::dds::default_server_port(232), 7400);
  EXPECT_NE(rp::dds::default_server_port(70), rp::dds::default_server_port(71));
}

}  // namespace

namespace {

TEST(ParticipantIds, ARobotsIdIsPastTheNodesAndItsPortsFit) {
  // Ports of id p on domain d: 7400 + 250 d + 10 + 2p (metatraffic) and
  // one more (user data), all below 65536.
  EXPECT_EQ(rp::dds::participant_id_for(0, 1), 33);
  EXPECT_NE(rp::dds::participant_id_for(93, 7), rp::dds::participant_id_for(93, 8));
  EXPECT_EQ(rp::dds::participant_id_for(93, 1000), 1032);
  EXPECT_LE(7400 + 250 * 93 + 11 + 2 * rp::dds::participant_id_for(93, 1000), 65535);
  EXPECT_EQ(rp::dds::participant_id_for(232, 1000), -1) << "7400 + 58000 + 11 + 2064 passes 65535: Fast DDS chooses";
  EXPECT_EQ(rp::dds::participant_id_for(232, 1), 33) << "a small id fits on the last domain";
}

}  // namespace

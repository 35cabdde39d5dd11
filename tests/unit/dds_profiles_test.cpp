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

constexpr Qos kRoles[] = {Qos::Lockstep, Qos::LockstepKeyed, Qos::Step, Qos::Latched, Qos::Collect};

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

TEST_F(QosProfiles, DataSharingIsOffOnUdpAndForTheReadersOfNodesThatOutliveTheirWriters) {
  for_each_profile([](const std::string& name, bool writer, Transport t, bool outlives) {
    const bool expect_sharing = t == Transport::Shm && (writer || !outlives);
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

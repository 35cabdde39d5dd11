#pragma once
// The type support every reader and writer of ours uses: the generated one,
// made safe against bytes that are not a sample. No middleware beyond the
// generated types.

#include <fastdds/rtps/common/SerializedPayload.h>

#include <exception>

namespace rp::dds {

/// A generated PubSubType whose deserialize refuses bytes that are not a T
/// instead of throwing (found by fuzz_samples: a bad encapsulation header
/// threw fastcdr's BadParamException out of the generated code, which
/// catches only its own NotEnoughMemoryException). Refused, the sample is
/// dropped by Fast DDS as one that does not deserialize; thrown, it left
/// the reader's take through our catch with the reader's history unknown.
template <typename Generated>
class Checked : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const std::exception&) {
      return false;
    }
  }
};

}  // namespace rp::dds

#pragma once
// What every DDS unit test needs: the loopback profile and this binary's own domain id (set by
// ctest through ENV; filled in here too so a binary run by hand behaves the same), and a topic
// name unique to the running test case so cases never see each other's samples.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "mato/dds/participant.hpp"
#include "mato/dds/topic.hpp"

namespace mato::dds::test {

inline void use_loopback_profile(const char* default_domain_id) {
  setenv("CYCLONEDDS_URI", "file://" MATO_DEPLOY_DIR "/dds/loopback.xml", /*overwrite=*/0);
  setenv("MATO_DOMAIN_ID", default_domain_id, /*overwrite=*/0);
}

inline std::string unique_topic_name(const char* base) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string("test/") + info->test_suite_name() + "/" + info->name() + "/" + base;
}

// A spec with the same type, profile and validation as `spec` on a topic private to this test case.
template <Message T> struct PrivateTopic {
  explicit PrivateTopic(const TopicSpec<T>& spec)
      : name(unique_topic_name(spec.name.data())), qos(spec.qos), validation(spec.validation) {}
  TopicSpec<T> spec() const { return {name, qos, validation}; }
  std::string name;
  QosProfile qos;
  Validation validation;
};

inline constexpr Nanoseconds kSecond = 1'000'000'000;

}  // namespace mato::dds::test

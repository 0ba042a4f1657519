// The generated topic types on a real Cyclone DDS domain over loopback: a JobStatus written
// before its reader exists reaches the late joiner (transient-local, keep-last 1), and the
// reader wakes on a waitset, not by polling.
#include <cstdlib>
#include <cstring>
#include <string>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "crashsweep.h"

namespace {

dds_domainid_t test_domain() {
  const char* text = std::getenv("CRASHSWEEP_TEST_DOMAIN");
  return text == nullptr ? 90 : static_cast<dds_domainid_t>(std::strtoul(text, nullptr, 10));
}

// deletes a DDS entity (and its children) at scope exit
struct Entity {
  dds_entity_t handle;
  explicit Entity(dds_entity_t h) : handle(h) {}
  ~Entity() {
    if (handle > 0) dds_delete(handle);
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
};

TEST(IdlRoundTrip, TransientLocalJobStatusReachesALateReader) {
  const Entity participant(dds_create_participant(test_domain(), nullptr, nullptr));
  ASSERT_GT(participant.handle, 0) << dds_strretcode(participant.handle);

  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t topic = dds_create_topic(participant.handle, &crashsweep_JobStatus_desc,
                                              "crashsweep_JobStatus_test", qos, nullptr);
  ASSERT_GT(topic, 0) << dds_strretcode(topic);
  const dds_entity_t writer = dds_create_writer(participant.handle, topic, qos, nullptr);
  ASSERT_GT(writer, 0) << dds_strretcode(writer);

  // two samples of one key: keep-last 1 leaves only the second for a late joiner
  crashsweep_JobStatus status{};
  status.job_id = const_cast<char*>("job-1");
  status.name = const_cast<char*>("roundtrip");
  status.state = crashsweep_JOB_RUNNING;
  status.cases_total = 9;
  status.cases_done = 3;
  status.message = const_cast<char*>("");
  ASSERT_EQ(dds_write(writer, &status), DDS_RETCODE_OK);
  status.cases_done = 4;
  status.cases_per_second = 2.5;
  ASSERT_EQ(dds_write(writer, &status), DDS_RETCODE_OK);

  const dds_entity_t reader = dds_create_reader(participant.handle, topic, qos, nullptr);
  ASSERT_GT(reader, 0) << dds_strretcode(reader);
  dds_delete_qos(qos);

  const dds_entity_t waitset = dds_create_waitset(participant.handle);
  ASSERT_GT(waitset, 0);
  const dds_entity_t readable = dds_create_readcondition(reader, DDS_ANY_STATE);
  ASSERT_GT(readable, 0);
  ASSERT_EQ(dds_waitset_attach(waitset, readable, reader), DDS_RETCODE_OK);
  const dds_return_t triggered = dds_waitset_wait(waitset, nullptr, 0, DDS_SECS(10));
  ASSERT_GT(triggered, 0) << "no JobStatus within 10 s";

  void* samples[2] = {nullptr, nullptr};
  dds_sample_info_t infos[2];
  const dds_return_t taken = dds_take(reader, samples, infos, 2, 2);
  ASSERT_EQ(taken, 1);
  ASSERT_TRUE(infos[0].valid_data);
  const auto* received = static_cast<const crashsweep_JobStatus*>(samples[0]);
  EXPECT_STREQ(received->job_id, "job-1");
  EXPECT_EQ(received->state, crashsweep_JOB_RUNNING);
  EXPECT_EQ(received->cases_total, 9u);
  EXPECT_EQ(received->cases_done, 4u);
  EXPECT_DOUBLE_EQ(received->cases_per_second, 2.5);
  EXPECT_EQ(dds_return_loan(reader, samples, taken), DDS_RETCODE_OK);
}

TEST(IdlRoundTrip, CaseAssignmentCarriesItsParameters) {
  const Entity participant(dds_create_participant(test_domain(), nullptr, nullptr));
  ASSERT_GT(participant.handle, 0);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t topic = dds_create_topic(participant.handle, &crashsweep_CaseAssignment_desc,
                                              "crashsweep_CaseAssignment_test", qos, nullptr);
  ASSERT_GT(topic, 0);
  const dds_entity_t reader = dds_create_reader(participant.handle, topic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant.handle, topic, qos, nullptr);
  ASSERT_GT(reader, 0);
  ASSERT_GT(writer, 0);
  dds_delete_qos(qos);

  crashsweep_CaseParameter parameters[2]{};
  parameters[0].name = const_cast<char*>("ptw_kph");
  parameters[0].kind = crashsweep_PARAM_NUMBER;
  parameters[0].number_value = 50.0;
  parameters[0].text_value = const_cast<char*>("");
  parameters[1].name = const_cast<char*>("vehicle");
  parameters[1].kind = crashsweep_PARAM_TEXT;
  parameters[1].text_value = const_cast<char*>("van");
  crashsweep_CaseAssignment assignment{};
  assignment.job_id = const_cast<char*>("job-2");
  assignment.case_index = 7;
  assignment.worker_id = const_cast<char*>("worker-a");
  assignment.attempt = 2;
  assignment.scenario = const_cast<char*>("ptw-frontal");
  assignment.case_key = const_cast<char*>("abc");
  assignment.parameters._length = 2;
  assignment.parameters._maximum = 2;
  assignment.parameters._buffer = parameters;
  assignment.parameters._release = false;
  ASSERT_EQ(dds_write(writer, &assignment), DDS_RETCODE_OK);

  const dds_entity_t waitset = dds_create_waitset(participant.handle);
  const dds_entity_t readable = dds_create_readcondition(reader, DDS_ANY_STATE);
  ASSERT_EQ(dds_waitset_attach(waitset, readable, reader), DDS_RETCODE_OK);
  ASSERT_GT(dds_waitset_wait(waitset, nullptr, 0, DDS_SECS(10)), 0);
  void* samples[1] = {nullptr};
  dds_sample_info_t infos[1];
  ASSERT_EQ(dds_take(reader, samples, infos, 1, 1), 1);
  const auto* received = static_cast<const crashsweep_CaseAssignment*>(samples[0]);
  EXPECT_EQ(received->case_index, 7u);
  EXPECT_EQ(received->attempt, 2u);
  ASSERT_EQ(received->parameters._length, 2u);
  EXPECT_STREQ(received->parameters._buffer[1].text_value, "van");
  EXPECT_DOUBLE_EQ(received->parameters._buffer[0].number_value, 50.0);
  EXPECT_EQ(dds_return_loan(reader, samples, 1), DDS_RETCODE_OK);
}

}  // namespace

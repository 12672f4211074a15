// The participant client's own promises: call order is enforced with messages that name the
// call, and a dead or silent broker gives an exception naming what was awaited, never a hang.
#include <gtest/gtest.h>

#include "broker_harness.hpp"

using namespace coupler_test;
using coupler::CouplingError;
using coupler::Participant;
using coupler::Role;

namespace {

template <class F>
std::string logic_error_of(F f) {
  try {
    f();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "(no logic_error)";
}

}  // namespace

TEST(ParticipantApi, CallsBeforeConnectNameTheCall) {
  Participant p;
  EXPECT_EQ(logic_error_of([&] { p.propose(1e-3, "acoustic"); }),
            "propose() called before connect()");
  EXPECT_EQ(logic_error_of([&] { p.wait_grant(); }), "wait_grant() called before connect()");
  EXPECT_EQ(logic_error_of([&] { p.receive_loads(); }), "receive_loads() called before connect()");
  EXPECT_EQ(logic_error_of([&] { p.finish("{}"); }), "finish() called before connect()");
  EXPECT_NO_THROW(p.abort("nothing to abort"));
}

TEST(ParticipantApi, CallOrderInsideARun) {
  BrokerThread b;
  Participant fluid, solid;
  fluid.connect(b.endpoint(), Role::fluid, "fluid", "secret");
  solid.connect(b.endpoint(), Role::solid, "solid", "secret");
  EXPECT_EQ(logic_error_of([&] { fluid.wait_grant(); }), "wait_grant() called before propose()");
  EXPECT_NE(logic_error_of([&] {
              fluid.send_kinematics(dummy_kinematics(1));
            }).find("is for the solid participant; this one is the fluid"),
            std::string::npos);
  EXPECT_EQ(logic_error_of([&] { solid.send_kinematics(dummy_kinematics(1)); }),
            "send_kinematics() for window 0 before propose() for it");
  EXPECT_NE(logic_error_of([&] {
              fluid.send_loads(loads_for(dummy_kinematics(1)));
            }).find("before wait_grant()"),
            std::string::npos);
  fluid.propose(1e-3, "acoustic");
  EXPECT_NE(logic_error_of([&] { fluid.propose(1e-3, "acoustic"); }).find("propose() called twice"),
            std::string::npos);
  EXPECT_NE(logic_error_of([&] { fluid.finish("{}"); }).find("before the final window"),
            std::string::npos);
  EXPECT_THROW(solid.propose(-1.0, "broken"), std::invalid_argument);
}

TEST(ParticipantApi, NoBrokerMeansADeadlineErrorNotAHang) {
  const std::string dir = make_temp_dir();
  Participant p;
  const auto start = std::chrono::steady_clock::now();
  try {
    p.connect("ipc://" + dir + "/nobody.sock", Role::fluid, "fluid", "secret",
              std::chrono::milliseconds(300));
    FAIL() << "connect() returned without a broker";
  } catch (const CouplingError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("waited"), std::string::npos) << what;
    EXPECT_NE(what.find("the registration reply"), std::string::npos) << what;
    EXPECT_NE(what.find("nobody.sock"), std::string::npos) << what;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  std::filesystem::remove_all(dir);
}

TEST(ParticipantApi, ABrokerThatFallsSilentIsDetected) {
  // A fake broker: accepts the registration with a 0.3 s liveness timeout, then says nothing.
  const std::string dir = make_temp_dir();
  const std::string endpoint = "ipc://" + dir + "/mute.sock";
  zmq::context_t context;
  zmq::socket_t router(context, zmq::socket_type::router);
  router.set(zmq::sockopt::linger, 0);
  router.bind(endpoint);
  std::thread fake([&] {
    std::vector<zmq::message_t> frames;
    zmq::pollitem_t item{router.handle(), 0, ZMQ_POLLIN, 0};
    zmq::poll(&item, 1, std::chrono::milliseconds(3000));
    if (!zmq::recv_multipart(router, std::back_inserter(frames))) return;
    fsi::v1::Envelope reply;
    reply.set_protocol_version(1);
    auto* r = reply.mutable_registration_reply();
    r->set_accepted(true);
    r->mutable_parameters()->set_run_id("mute");
    r->mutable_parameters()->set_end_time(1.0);
    r->mutable_parameters()->set_heartbeat_interval(0.05);
    r->mutable_parameters()->set_liveness_timeout(0.3);
    r->mutable_parameters()->set_window_timeout(60.0);
    router.send(frames[0], zmq::send_flags::sndmore);
    router.send(zmq::buffer(reply.SerializeAsString()));
  });
  Participant p;
  p.connect(endpoint, Role::fluid, "fluid", "secret", std::chrono::milliseconds(3000));
  fake.join();
  p.propose(1e-3, "acoustic");
  try {
    p.wait_grant();
    FAIL() << "wait_grant() returned from a mute broker";
  } catch (const CouplingError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no message from the broker"), std::string::npos) << what;
    EXPECT_NE(what.find("the grant of window 0"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

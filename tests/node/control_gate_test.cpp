// The control gate: whose START, END, NEXT and SHUTDOWN a process obeys.
#include <gtest/gtest.h>

#include "control_gate.h"

namespace {

using gs::node::ControlGate;
using gs::transport::SampleOrigin;
using gs::wire::ControlKind;

gs::wire::EpisodeControl control(ControlKind kind) {
  gs::wire::EpisodeControl c;
  c.kind = static_cast<uint8_t>(kind);
  return c;
}

const SampleOrigin kEnvServer{11}, kOutsider{22}, kRestarted{33};

TEST(ControlGate, ObeysTheWriterOfTheFirstStartAndRefusesAnotherShutdown) {
  ControlGate gate;
  EXPECT_EQ(gate.admit(control(ControlKind::Start), kEnvServer), "");
  EXPECT_EQ(gate.admit(control(ControlKind::Shutdown), kOutsider),
            "writer: a SHUTDOWN not from the env server's writer (that of the last START)");
  EXPECT_EQ(gate.admit(control(ControlKind::End), kOutsider),
            "writer: an END not from the env server's writer (that of the last START)");
  EXPECT_EQ(gate.admit(control(ControlKind::Next), kOutsider),
            "writer: a NEXT not from the env server's writer (that of the last START)");
  EXPECT_EQ(gate.admit(control(ControlKind::End), kEnvServer), "");
  EXPECT_EQ(gate.admit(control(ControlKind::Next), kEnvServer), "");
  EXPECT_EQ(gate.admit(control(ControlKind::Shutdown), kEnvServer), "");
}

TEST(ControlGate, AStartFromANewWriterBindsToIt) {  // a restarted env server
  ControlGate gate;
  EXPECT_EQ(gate.admit(control(ControlKind::Start), kEnvServer), "");
  EXPECT_EQ(gate.admit(control(ControlKind::Start), kRestarted), "");
  EXPECT_NE(gate.admit(control(ControlKind::Shutdown), kEnvServer), "");
  EXPECT_EQ(gate.admit(control(ControlKind::Shutdown), kRestarted), "");
}

TEST(ControlGate, ReadyAndUnknownKindsPassFromAnyone) {
  ControlGate gate;
  EXPECT_EQ(gate.admit(control(ControlKind::Start), kEnvServer), "");
  EXPECT_EQ(gate.admit(control(ControlKind::Ready), kOutsider), "");
  gs::wire::EpisodeControl odd;
  odd.kind = 77;  // the process's own check drops it, naming the kind
  EXPECT_EQ(gate.admit(odd, kOutsider), "");
}

TEST(ControlGate, BeforeAnyStartTheFirstControllerBinds) {  // a run whose journal is complete: SHUTDOWN alone
  ControlGate gate;
  EXPECT_EQ(gate.admit(control(ControlKind::Shutdown), kEnvServer), "");
}

}  // namespace

#include "link/robot_state.hpp"

namespace capek {

const char* to_string(SessionState s) {
  switch (s) {
    case SessionState::Idle: return "IDLE";
    case SessionState::MonitoringWait: return "MONITORING_WAIT";
    case SessionState::MonitoringReady: return "MONITORING_READY";
    case SessionState::CommandingWait: return "COMMANDING_WAIT";
    case SessionState::CommandingActive: return "COMMANDING_ACTIVE";
  }
  return "?";
}

const char* to_string(ConnectionQuality q) {
  switch (q) {
    case ConnectionQuality::Poor: return "POOR";
    case ConnectionQuality::Fair: return "FAIR";
    case ConnectionQuality::Good: return "GOOD";
    case ConnectionQuality::Excellent: return "EXCELLENT";
  }
  return "?";
}

const char* to_string(SafetyState s) {
  switch (s) {
    case SafetyState::Normal: return "NORMAL_OPERATION";
    case SafetyState::StopLevel0: return "SAFETY_STOP_LEVEL_0";
    case SafetyState::StopLevel1: return "SAFETY_STOP_LEVEL_1";
    case SafetyState::StopLevel2: return "SAFETY_STOP_LEVEL_2";
  }
  return "?";
}

const char* to_string(OperationMode m) {
  switch (m) {
    case OperationMode::Test1: return "TEST_MODE_1";
    case OperationMode::Test2: return "TEST_MODE_2";
    case OperationMode::Automatic: return "AUTOMATIC_MODE";
  }
  return "?";
}

const char* to_string(DriveState d) {
  switch (d) {
    case DriveState::Off: return "OFF";
    case DriveState::Transitioning: return "TRANSITIONING";
    case DriveState::Active: return "ACTIVE";
  }
  return "?";
}

}  // namespace capek

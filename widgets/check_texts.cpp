// The connection check's hints (core/check/connection_check.hpp: CheckHint) in the operator's
// words: the core words them in English for report.md, summary.json and `capek check`.
#include "check/connection_check.hpp"
#include "texts.hpp"

namespace capek::console {

QString Texts::check_hint(CheckHint h, const std::string& tool) {
  switch (h) {
    case CheckHint::None: return {};
    case CheckHint::StartFri:
      return tr("Start the FRI application on the smartPAD with this PC as its client (IP and port), then check again.");
    case CheckHint::SendPeriodConfig:
      return tr("Check the FRI configuration (setSendPeriodMilliSec) of the robot application.");
    case CheckHint::PeriodNotAllowed:
      return tr("Set sendPeriod × receiveMultiplier in the robot application to a period the controller settings allow, or correct the settings.");
    case CheckHint::SessionEnds:
      return tr("Look at the smartPAD's FRI messages; a session that ends by itself cannot be commanded.");
    case CheckHint::Network:
      return tr("Check the network between this PC and the controller (a direct cable, no switch under load) and this PC's load.");
    case CheckHint::RepliesMissing:
      return tr("Replies were missing: look at this PC's load and the network; run the check again.");
    case CheckHint::IdlePc:
      return tr("Run the check on an idle PC, with the real-time priority allowed (ulimit -r), on a direct cable.");
    case CheckHint::HoldPosition:
      return tr("Run the check while the robot application holds its position (positionHold).");
    case CheckHint::ReleaseStop:
      return tr("Release the stop and acknowledge it on the smartPAD before commanding.");
    case CheckHint::FriConfig:
      return tr("Check the robot application's FRI configuration.");
    case CheckHint::KeepMode:
      return tr("Keep the mode selector in one position while the cell runs.");
    case CheckHint::SwitchToAut:
      return tr("Switch to AUT for the cell's runs (T1 is fine for a first careful motion).");
    case CheckHint::DrivesOn:
      return tr("Switch the drives on (the robot application's motion enables them) and check again.");
    case CheckHint::PositionHold:
      return tr("Use positionHold with a PositionControlMode (or JointImpedanceControlMode) in the robot application.");
    case CheckHint::AwayFromLimit:
      return tr("Move the robot away from the limit on the smartPAD (or with the console's limit recovery).");
    case CheckHint::FartherFromLimits:
      return tr("Start from a pose farther from the limits (the cell's P3).");
    case CheckHint::EStopIo:
      return tr("Add EStop.SmartPad, EStop.ExternalA/B and EStop.Partner to the FRI I/O configuration.");
    case CheckHint::ReleaseEStop:
      return tr("Release it (or fit the partner jumper plug) and acknowledge on the smartPAD.");
    case CheckHint::IoBoxIo:
      return tr("Add IOBox.Terminals to the FRI I/O configuration.");
    case CheckHint::IoWiring:
      return tr("Check the I/O box's wiring against io/io-box.yaml of the resources (resources/ in the source tree, /usr/share/capek/ installed).");
    case CheckHint::BrushOff:
      return tr("Switch the brush output off on the smartPAD.");
    case CheckHint::ClockSync:
      return tr("Check the controller's time synchronisation (NTP) and its load; compare the smartPAD's FRI jitter.");
    case CheckHint::Calibrate:
      return tr("Check which tool is mounted, or run `capek calibrate --tool %1 --out FILE --robot HOST` and use "
                "the calibrated file.")
          .arg(QString::fromStdString(tool));
  }
  return {};
}

}  // namespace capek::console

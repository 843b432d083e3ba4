#pragma once
#include <QString>
#include <QStringList>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "record/meta_json.hpp"
#include "record/recording.hpp"
#include "record/sample.hpp"
#include "sample_history.hpp"

namespace capek::console {

// What a folder or a file to replay holds: the samples.csv, its meta.json, and an experiment's
// report.md and PNG plots when they are there.
struct ReplayFiles {
  QString csv, meta, folder, report;  // report: empty when there is none
  QStringList pngs;
};
// DIR (its samples.csv, or its one *.csv) or FILE. Nothing, and `error` says why, when there is no CSV.
std::optional<ReplayFiles> find_replay_files(const QString& path, QString* error);

// One channel of the live console's plots (sample_history's Channel) over a recording: the
// recording's floats (or a derived column), times `scale` into the plots' units (° and mm). Empty
// when the file lacks the column.
struct ReplayChannel {
  std::span<const float> y;
  double scale = 1;
};

// A recording opened for replay: the store, what meta.json says, and the plots' channels.
struct LoadedRecording {
  ReplayFiles files;
  Recording rec;
  std::optional<RunMeta> meta;
  QString meta_error, meta_warning;  // meta_error: missing or unreadable meta.json
  std::array<ReplayChannel, kChannelCount> channels;
  bool controller_wrench = false;  // the wrench chart shows fcx… (else the raw fx…)

  // The recorded state at `row` as a Sample (joints, flange, wrench…), for the 3D view.
  Sample sample_at(std::size_t row) const;
  // The channel's value at `row` in the plots' units; NaN without the column.
  double value(int channel, std::size_t row) const;
  // The first time the column (brush_on, estop, fault) is non-zero; nullopt if never.
  std::optional<double> first_time_nonzero(const char* column) const;

  std::array<std::vector<float>, 3> p_minus_r;  // the derived p − r columns the channels point into
};

// Finds the files, reads the CSV (streamed, compact), meta.json, and sets up the channels. Runs
// on any thread (no Qt GUI objects). `progress` as RecordingLoadOptions'.
std::shared_ptr<LoadedRecording> load_replay(const QString& path, const std::function<bool(double)>& progress = {});

}  // namespace capek::console

#include "replay_data.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <cmath>
#include <limits>

#include "record/run_meta_reader.hpp"

namespace capek::console {
namespace {

// "q3_rad": appended, not operator+ (GCC 12 warns falsely on "literal" + std::string under -O3).
std::string indexed(const char* prefix, int i, const char* unit) {
  std::string s(prefix);
  s += std::to_string(i);
  s += unit;
  return s;
}

}  // namespace

std::optional<ReplayFiles> find_replay_files(const QString& path, QString* error) {
  const QFileInfo info(path);
  ReplayFiles f;
  if (info.isDir()) {
    const QDir dir(path);
    if (dir.exists(QStringLiteral("samples.csv"))) {
      f.csv = dir.filePath(QStringLiteral("samples.csv"));
    } else {
      const QStringList csvs = dir.entryList({QStringLiteral("*.csv")}, QDir::Files, QDir::Name);
      if (csvs.size() != 1) {
        if (error)
          *error = csvs.isEmpty()
                       ? QCoreApplication::translate("Replay", "%1: no samples.csv in this folder").arg(path)
                       : QCoreApplication::translate("Replay", "%1: no samples.csv, and %2 other CSV files: open one of them")
                             .arg(path)
                             .arg(csvs.size());
        return std::nullopt;
      }
      f.csv = dir.filePath(csvs.front());
    }
  } else if (info.isFile()) {
    f.csv = info.absoluteFilePath();
  } else {
    if (error) *error = QCoreApplication::translate("Replay", "%1: no such file or folder").arg(path);
    return std::nullopt;
  }
  const QDir dir = QFileInfo(f.csv).absoluteDir();
  f.folder = dir.absolutePath();
  f.meta = dir.filePath(QStringLiteral("meta.json"));
  if (dir.exists(QStringLiteral("report.md"))) f.report = dir.filePath(QStringLiteral("report.md"));
  for (const QString& png : dir.entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name)) f.pngs << dir.filePath(png);
  return f;
}

std::shared_ptr<LoadedRecording> load_replay(const QString& path, const std::function<bool(double)>& progress) {
  auto r = std::make_shared<LoadedRecording>();
  QString error;
  const auto files = find_replay_files(path, &error);
  if (!files) {
    r->rec.error = error.toStdString();
    return r;
  }
  r->files = *files;
  RecordingLoadOptions options;
  options.progress = progress;
  r->rec = load_recording(r->files.csv.toStdString(), options);
  if (!QFileInfo::exists(r->files.meta)) {
    r->meta_error = QCoreApplication::translate("Replay", "no meta.json beside the CSV: settings, tool and fault codes unknown");
  } else {
    std::string why, warning;
    r->meta = read_run_meta(r->files.meta.toStdString(), &why, &warning);
    if (!r->meta) r->meta_error = QString::fromStdString(why);
    r->meta_warning = QString::fromStdString(warning);
  }
  const Recording& rec = r->rec;
  auto set = [&](int channel, const char* column, double scale) {
    if (const auto* c = rec.column(column)) r->channels[static_cast<std::size_t>(channel)] = {*c, scale};
  };
  r->controller_wrench = rec.column("fcx_n") != nullptr;
  const char* const ctrl[6] = {"fcx_n", "fcy_n", "fcz_n", "mcx_nm", "mcy_nm", "mcz_nm"};
  const char* const raw[6] = {"fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"};
  for (int i = 0; i < 6; ++i) set(kFx + i, r->controller_wrench ? ctrl[i] : raw[i], 1);
  for (int i = 0; i < 7; ++i) set(kTau1 + i, indexed("tau_ext", i + 1, "_nm").c_str(), 1);
  const char* const xd[3] = {"xdx_m", "xdy_m", "xdz_m"};
  const char* const p[3] = {"px_m", "py_m", "pz_m"};
  const char* const ref[3] = {"rx_m", "ry_m", "rz_m"};
  for (int i = 0; i < 3; ++i) {
    set(kXdX + i, xd[i], 1e3);
    const auto* a = rec.column(p[i]);
    const auto* b = rec.column(ref[i]);
    if (a && b) {
      auto& d = r->p_minus_r[static_cast<std::size_t>(i)];
      d.resize(a->size());
      for (std::size_t k = 0; k < d.size(); ++k) d[k] = (*a)[k] - (*b)[k];
      r->channels[static_cast<std::size_t>(kDispX + i)] = {d, 1e3};
    }
  }
  for (int i = 0; i < 7; ++i) set(kQ1 + i, indexed("q", i + 1, "_rad").c_str(), 180.0 / M_PI);
  set(kRawFx, "fx_n", 1);
  return r;
}

double LoadedRecording::value(int channel, std::size_t row) const {
  const ReplayChannel& c = channels[static_cast<std::size_t>(channel)];
  if (row >= c.y.size()) return std::numeric_limits<double>::quiet_NaN();
  return c.scale * c.y[row];
}

Sample LoadedRecording::sample_at(std::size_t row) const {
  Sample s;
  if (row >= rec.rows()) return s;
  s.t_s = rec.t_s[row];
  auto get = [&](const std::string& name, double fallback = 0) {
    const auto* c = rec.column(name);
    return c ? static_cast<double>((*c)[row]) : fallback;
  };
  for (int i = 0; i < kJoints; ++i) {
    s.q_rad[i] = get(indexed("q", i + 1, "_rad"));
    s.qc_rad[i] = get(indexed("qc", i + 1, "_rad"), s.q_rad[i]);
    s.tau_ext_nm[i] = get(indexed("tau_ext", i + 1, "_nm"));
  }
  const char* const raw[6] = {"fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"};
  const char* const ctrl[6] = {"fcx_n", "fcy_n", "fcz_n", "mcx_nm", "mcy_nm", "mcz_nm"};
  for (int i = 0; i < 6; ++i) {
    s.wrench_raw[i] = get(raw[i]);
    s.wrench_ctrl[i] = get(ctrl[i], s.wrench_raw[i]);
  }
  const char* const p[3] = {"px_m", "py_m", "pz_m"};
  const char* const ref[3] = {"rx_m", "ry_m", "rz_m"};
  for (int i = 0; i < 3; ++i) {
    s.flange_p_m[i] = get(p[i]);
    s.reference_p_m[i] = get(ref[i], s.flange_p_m[i]);
  }
  s.brush_on = get("brush_on") != 0;
  s.estop = get("estop") != 0;
  const double fault = get("fault");
  s.fault = fault >= 0 && fault <= 65535 ? static_cast<std::uint16_t>(fault) : 0;
  return s;
}

std::optional<double> LoadedRecording::first_time_nonzero(const char* column) const {
  const auto* c = rec.column(column);
  if (!c) return std::nullopt;
  for (std::size_t k = 0; k < c->size(); ++k)
    if ((*c)[k] != 0) return rec.t_s[k];
  return std::nullopt;
}

}  // namespace capek::console

#include "recording_panel.hpp"

#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "language.hpp"
#include "controller_facade.hpp"
#include "texts.hpp"

namespace capek::console {

RecordingPanel::RecordingPanel(ControllerFacade* facade, QWidget* parent) : QWidget(parent), facade_(facade) {
  auto* layout = new QVBoxLayout(this);
  box_ = new QGroupBox(this);
  auto* form = new QFormLayout(box_);
  folder_label_ = new QLabel(box_);
  folder_ = new QLineEdit(box_);
  folder_->setText(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                   QStringLiteral("/capek-recordings"));
  browse_ = new QPushButton(box_);
  auto* row = new QHBoxLayout;
  row->addWidget(folder_, 1);
  row->addWidget(browse_);
  form->addRow(folder_label_, row);
  toggle_ = new QPushButton(box_);
  toggle_->setObjectName(QStringLiteral("recordToggle"));
  form->addRow(toggle_);
  state_ = new QLabel(box_);
  samples_ = new QLabel(box_);
  samples_->setObjectName(QStringLiteral("recordSamples"));
  drops_ = new QLabel(box_);
  drops_->setObjectName(QStringLiteral("recordDrops"));
  size_ = new QLabel(box_);
  error_ = new QLabel(box_);
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color:#b00000"));
  form->addRow(state_);
  form->addRow(samples_);
  form->addRow(drops_);
  form->addRow(size_);
  form->addRow(error_);
  layout->addWidget(box_);
  layout->addStretch(1);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Recording folder"), folder_->text());
    if (!d.isEmpty()) setFolder(d);
  });
  connect(folder_, &QLineEdit::editingFinished, this, [this] { Q_EMIT folderChanged(folder_->text()); });
  connect(toggle_, &QPushButton::clicked, this, [this] {
    if (facade_->recording())
      stopRecording();
    else
      startRecording(nullptr);  // a failure is shown in error_
  });
  connect(facade_, &ControllerFacade::updated, this, &RecordingPanel::refresh);
  retranslate();
}

void RecordingPanel::setFolder(const QString& folder) {
  folder_->setText(folder);
  Q_EMIT folderChanged(folder);
}

QString RecordingPanel::errorText() const {
  return error_->text();
}

QString RecordingPanel::folder() const {
  return folder_->text();
}

bool RecordingPanel::startRecording(QString* error) {
  const QString dir =
      QDir(folder_->text()).filePath(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")));
  error_phrase_ = {};
  const bool started = facade_->start_recording(dir, &error_phrase_);
  if (started) last_dir_ = dir;
  error_->setText(Texts::phrase(error_phrase_));
  if (!started && error) *error = error_->text();
  refresh();
  return started;
}

void RecordingPanel::stopRecording() {
  facade_->stop_recording();
  error_phrase_ = facade_->recorder().error();
  error_->setText(Texts::phrase(error_phrase_));
  refresh();
}

void RecordingPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void RecordingPanel::retranslate() {
  box_->setTitle(tr("Recording (CSV + meta.json)"));
  folder_label_->setText(tr("Folder"));
  browse_->setText(tr("Browse…"));
  folder_->setToolTip(tr("Each recording goes into a new subfolder of this one"));
  browse_->setToolTip(tr("Choose the folder"));
  toggle_->setToolTip(tr("Every sample into samples.csv, the run's settings into meta.json"));
  drops_->setToolTip(tr("Samples the recorder could not keep; anything but 0 means a gap in the file"));
  error_->setText(Texts::phrase(error_phrase_));
  refresh();
}

void RecordingPanel::refresh() {
  const Recorder& r = facade_->recorder();
  const bool on = facade_->recording();
  toggle_->setText(on ? tr("Stop recording") : tr("Start recording"));
  state_->setText(on ? tr("Recording to %1").arg(last_dir_)
                     : (last_dir_.isEmpty() ? tr("Not recording") : tr("Last recording: %1").arg(last_dir_)));
  samples_->setText(tr("Samples: %1").arg(r.samples_written()));
  drops_->setText(tr("Drops: %1").arg(r.drops()));
  drops_->setStyleSheet(r.drops() ? QStringLiteral("color:white;background:#c81e1e") : QString());
  size_->setText(tr("File size: %1").arg(Language::locale().formattedDataSize(static_cast<qint64>(r.bytes_written()))));
}

}  // namespace capek::console

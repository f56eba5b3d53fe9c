#pragma once
/// @file PacsDialog.h
/// @brief File › Open from PACS: the DICOM node (with Test Connection), a search by patient,
/// dates, modality and accession number, the studies and their series as a tree, and the
/// retrieve of a series into the cache, with progress and Cancel. The network runs in the
/// background (btv::PacsClient on Qt's thread pool): the window never waits on it.

#include "PacsLink.h"

#include "core/Progress.h"

#include <QDialog>
#include <QFutureWatcher>

#include <atomic>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;
class QTreeWidget;

namespace btview {

/// @brief Finds and retrieves a series from a PACS.
///
/// Usage:
/// @code
///   PacsDialog d(this);
///   connect(&d, &PacsDialog::retrieved, this, [&](const QString &folder) { open(folder); });
///   d.exec();
/// @endcode
class PacsDialog : public QDialog {
  Q_OBJECT

public:
  explicit PacsDialog(QWidget *parent = nullptr);
  ~PacsDialog() override;

  /// The node and cache as the fields give them, and the nodes set up (saved to the settings
  /// when they are used). The fields edit the node the list shows.
  [[nodiscard]] PacsSettings settings() const;
  /// C-ECHO the node (Test Connection).
  void testConnection();
  /// C-FIND with the search fields; the tree shows the studies found.
  void search();
  /// C-GET of the selected series into the cache (a complete one there is taken at once).
  void retrieve();
  /// Stops the running retrieve at its next image (what arrived stays; a retrieve resumes).
  void cancel();
  /// Whether a network operation runs.
  [[nodiscard]] bool busy() const;

signals:
  /// The series is complete in `folder`: the window opens it.
  void retrieved(const QString &folder);
  /// Each operation's end: `message` is what the status line shows, `ok` whether it worked.
  void finished(bool ok, const QString &message);

private:
  struct Outcome {
    bool ok = false;
    QString message;
    std::vector<btv::PacsStudy> studies;
    QString folder;      ///< a retrieve's series
    bool search = false; ///< a search's answer: the tree shows `studies`
  };
  void run(const QString &what, std::function<Outcome()> work);
  void done();
  void showStudies(const std::vector<btv::PacsStudy> &studies);

  QLineEdit *m_aeTitle = nullptr, *m_host = nullptr, *m_ourAeTitle = nullptr;
  QSpinBox *m_port = nullptr, *m_movePort = nullptr;
  QLineEdit *m_patient = nullptr, *m_patientId = nullptr, *m_dates = nullptr,
            *m_accession = nullptr;
  QComboBox *m_modality = nullptr, *m_nodes = nullptr;
  QPushButton *m_addNode = nullptr, *m_removeNode = nullptr;
  std::vector<btv::DicomNode> m_nodeList; ///< the nodes set up, as m_nodes lists them
  QTreeWidget *m_results = nullptr;
  QPushButton *m_echo = nullptr, *m_search = nullptr, *m_retrieve = nullptr, *m_cancel = nullptr;
  QProgressBar *m_progress = nullptr;
  QLabel *m_status = nullptr;
  QTimer *m_poll = nullptr;
  QFutureWatcher<Outcome> m_watcher;
  std::shared_ptr<btv::CancelToken> m_token;
  std::shared_ptr<std::atomic<double>> m_fraction;
  PacsSettings m_base; ///< what the fields do not show (the cache's folder and cap)
};

} // namespace btview

#include "PacsDialog.h"

#include "SeriesDialog.h"
#include "Threads.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace btview {

namespace {

QString qs(const std::string &s) {
  return QString::fromStdString(s);
}

/// "DOE^JANE" as "DOE, JANE".
QString personName(const std::string &pn) {
  QStringList parts = qs(pn).split(QLatin1Char('^'));
  while (!parts.isEmpty() && parts.back().isEmpty())
    parts.pop_back();
  return parts.size() <= 1 ? qs(pn) : parts[0] + QStringLiteral(", ") + parts.mid(1).join(' ');
}

} // namespace

PacsDialog::PacsDialog(QWidget *parent) : QDialog(parent), m_base(PacsSettings::load()) {
  setWindowTitle(tr("Open from PACS"));
  auto *server = new QGroupBox(tr("DICOM node"), this);
  auto *sf = new QFormLayout(server);
  m_aeTitle = new QLineEdit(qs(m_base.node.calledAeTitle), server);
  m_aeTitle->setObjectName(QStringLiteral("pacsAeTitle"));
  m_aeTitle->setMaxLength(16);
  m_host = new QLineEdit(qs(m_base.node.host), server);
  m_host->setObjectName(QStringLiteral("pacsHost"));
  m_port = new QSpinBox(server);
  m_port->setObjectName(QStringLiteral("pacsPort"));
  m_port->setRange(1, 65535);
  m_port->setValue(m_base.node.port);
  m_ourAeTitle = new QLineEdit(qs(m_base.node.callingAeTitle), server);
  m_ourAeTitle->setObjectName(QStringLiteral("pacsOurAeTitle"));
  m_ourAeTitle->setMaxLength(16);
  m_movePort = new QSpinBox(server);
  m_movePort->setObjectName(QStringLiteral("pacsMovePort"));
  m_movePort->setRange(0, 65535);
  m_movePort->setValue(m_base.movePort);
  m_movePort->setSpecialValueText(tr("off (C-GET)"));
  m_movePort->setToolTip(tr("Retrieve by C-MOVE to our own storage SCP on this port; the server "
                            "must know our AE title with this computer's address and the port"));
  m_echo = new QPushButton(tr("Test Connection"), server);
  m_echo->setObjectName(QStringLiteral("pacsEcho"));
  m_nodes = new QComboBox(server);
  m_nodes->setObjectName(QStringLiteral("pacsNodes"));
  m_addNode = new QPushButton(tr("Add Node"), server);
  m_addNode->setObjectName(QStringLiteral("pacsAddNode"));
  m_removeNode = new QPushButton(tr("Remove Node"), server);
  m_removeNode->setObjectName(QStringLiteral("pacsRemoveNode"));
  auto *nodeRow = new QHBoxLayout;
  nodeRow->addWidget(m_nodes, 1);
  nodeRow->addWidget(m_addNode);
  nodeRow->addWidget(m_removeNode);
  sf->addRow(tr("Node:"), nodeRow);
  m_nodeList = m_base.nodes;
  for (const btv::DicomNode &n : m_nodeList)
    m_nodes->addItem(qs(n.text()));
  m_nodes->setCurrentIndex(static_cast<int>(
      std::find(m_nodeList.begin(), m_nodeList.end(), m_base.node) - m_nodeList.begin()));
  sf->addRow(tr("AE title:"), m_aeTitle);
  sf->addRow(tr("Host:"), m_host);
  sf->addRow(tr("Port:"), m_port);
  sf->addRow(tr("Our AE title:"), m_ourAeTitle);
  sf->addRow(tr("C-MOVE to our port:"), m_movePort);
  sf->addRow(QString(), m_echo);

  auto *query = new QGroupBox(tr("Search"), this);
  auto *qf = new QFormLayout(query);
  m_patient = new QLineEdit(query);
  m_patient->setObjectName(QStringLiteral("pacsPatient"));
  m_patient->setPlaceholderText(tr("DOE^JANE, or with * and ?"));
  m_patientId = new QLineEdit(query);
  m_patientId->setObjectName(QStringLiteral("pacsPatientId"));
  m_dates = new QLineEdit(query);
  m_dates->setObjectName(QStringLiteral("pacsDates"));
  m_dates->setPlaceholderText(tr("YYYYMMDD-YYYYMMDD (either may be left out)"));
  m_modality = new QComboBox(query);
  m_modality->setObjectName(QStringLiteral("pacsModality"));
  m_modality->setEditable(true);
  m_modality->addItems({QString(), QStringLiteral("CT"), QStringLiteral("MR"), QStringLiteral("PT"),
                        QStringLiteral("OT")});
  m_accession = new QLineEdit(query);
  m_accession->setObjectName(QStringLiteral("pacsAccession"));
  m_search = new QPushButton(tr("Search"), query);
  m_search->setObjectName(QStringLiteral("pacsSearch"));
  m_search->setDefault(true);
  qf->addRow(tr("Patient name:"), m_patient);
  qf->addRow(tr("Patient ID:"), m_patientId);
  qf->addRow(tr("Study dates:"), m_dates);
  qf->addRow(tr("Modality:"), m_modality);
  qf->addRow(tr("Accession number:"), m_accession);
  qf->addRow(QString(), m_search);

  m_results = new QTreeWidget(this);
  m_results->setObjectName(QStringLiteral("pacsResults"));
  m_results->setHeaderLabels(
      {tr("Patient / series"), tr("ID / modality"), tr("Date"), tr("Images"), tr("Description")});
  m_results->setRootIsDecorated(true);
  m_results->header()->setStretchLastSection(true);

  m_retrieve = new QPushButton(tr("Retrieve and Open"), this);
  m_retrieve->setObjectName(QStringLiteral("pacsRetrieve"));
  m_retrieve->setEnabled(false);
  m_cancel = new QPushButton(tr("Cancel Retrieve"), this);
  m_cancel->setObjectName(QStringLiteral("pacsCancel"));
  m_cancel->setEnabled(false);
  m_progress = new QProgressBar(this);
  m_progress->setObjectName(QStringLiteral("pacsProgress"));
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_status = new QLabel(this);
  m_status->setObjectName(QStringLiteral("pacsStatus"));
  m_status->setWordWrap(true);
  m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto *close = new QDialogButtonBox(QDialogButtonBox::Close, this);

  auto *top = new QHBoxLayout;
  top->addWidget(server);
  top->addWidget(query, 1);
  auto *actions = new QHBoxLayout;
  actions->addWidget(m_retrieve);
  actions->addWidget(m_cancel);
  actions->addWidget(m_progress, 1);
  auto *layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(m_results, 1);
  layout->addLayout(actions);
  layout->addWidget(m_status);
  layout->addWidget(close);
  resize(900, 600);

  m_poll = new QTimer(this);
  m_poll->setInterval(100);
  connect(m_poll, &QTimer::timeout, this, [this] {
    if (m_fraction)
      m_progress->setValue(static_cast<int>(1000.0 * m_fraction->load()));
  });
  connect(&m_watcher, &QFutureWatcherBase::finished, this, &PacsDialog::done);
  connect(m_nodes, &QComboBox::currentIndexChanged, this, [this](int i) {
    if (i < 0 || i >= static_cast<int>(m_nodeList.size()))
      return;
    const btv::DicomNode &n = m_nodeList[static_cast<std::size_t>(i)];
    m_aeTitle->setText(qs(n.calledAeTitle));
    m_host->setText(qs(n.host));
    m_port->setValue(n.port);
    m_ourAeTitle->setText(qs(n.callingAeTitle));
  });
  connect(m_addNode, &QPushButton::clicked, this, [this] {
    // The fields as a node of its own; the node they were edited from keeps what it had.
    const btv::DicomNode n = settings().node;
    m_nodeList.push_back(n);
    m_nodes->addItem(qs(n.text()));
    m_nodes->setCurrentIndex(m_nodes->count() - 1);
  });
  connect(m_removeNode, &QPushButton::clicked, this, [this] {
    const int i = m_nodes->currentIndex();
    if (i < 0 || m_nodes->count() <= 1)
      return;
    m_nodeList.erase(m_nodeList.begin() + i);
    m_nodes->removeItem(i);
    settings().save();
  });
  connect(m_echo, &QPushButton::clicked, this, &PacsDialog::testConnection);
  connect(m_search, &QPushButton::clicked, this, &PacsDialog::search);
  connect(m_retrieve, &QPushButton::clicked, this, &PacsDialog::retrieve);
  connect(m_cancel, &QPushButton::clicked, this, &PacsDialog::cancel);
  connect(m_results, &QTreeWidget::itemSelectionChanged, this, [this] {
    const QList<QTreeWidgetItem *> sel = m_results->selectedItems();
    m_retrieve->setEnabled(!busy() && !sel.isEmpty() && sel.front()->parent() != nullptr);
  });
  connect(m_results, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem *item) {
    if (item->parent() != nullptr && !busy())
      retrieve();
  });
  connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

PacsDialog::~PacsDialog() {
  if (m_token)
    m_token->cancel();
  m_watcher.waitForFinished();
}

PacsSettings PacsDialog::settings() const {
  PacsSettings s = m_base;
  s.node.calledAeTitle = m_aeTitle->text().trimmed().toStdString();
  s.node.host = m_host->text().trimmed().toStdString();
  s.node.port = m_port->value();
  s.node.callingAeTitle = m_ourAeTitle->text().trimmed().toStdString();
  s.movePort = m_movePort->value();
  // The list, with the node the fields edit as they show it.
  s.nodes = m_nodeList;
  if (const int i = m_nodes->currentIndex(); i >= 0 && i < static_cast<int>(s.nodes.size()))
    s.nodes[static_cast<std::size_t>(i)] = s.node;
  else
    s.nodes.push_back(s.node);
  return s;
}

bool PacsDialog::busy() const {
  return m_watcher.isRunning();
}

void PacsDialog::run(const QString &what, std::function<Outcome()> work) {
  if (busy())
    return;
  const PacsSettings used = settings();
  used.save();
  m_nodeList = used.nodes;
  if (const int i = m_nodes->currentIndex(); i >= 0)
    m_nodes->setItemText(i, qs(used.node.text()));
  m_status->setText(what);
  for (QPushButton *b : {m_echo, m_search, m_retrieve})
    b->setEnabled(false);
  m_watcher.setFuture(threads::runInPool(&m_watcher, std::move(work)));
}

void PacsDialog::testConnection() {
  const PacsSettings s = settings();
  run(tr("Testing the connection to %1…").arg(qs(s.node.text())), [s] {
    const btv::Status ok = btv::PacsClient(s.node).echo();
    return ok ? Outcome{true, tr("%1 answers.").arg(qs(s.node.text())), {}, {}}
              : Outcome{false, qs(ok.error().message), {}, {}};
  });
}

void PacsDialog::search() {
  const PacsSettings s = settings();
  btv::PacsQuery q;
  q.patientName = m_patient->text().trimmed().toStdString();
  q.patientId = m_patientId->text().trimmed().toStdString();
  q.modality = m_modality->currentText().trimmed().toUpper().toStdString();
  q.accessionNumber = m_accession->text().trimmed().toStdString();
  const QString dates = m_dates->text().trimmed();
  if (!dates.isEmpty()) {
    static const QRegularExpression form(QStringLiteral("^(\\d{8})?(-(\\d{8})?)?$"));
    const QRegularExpressionMatch m = form.match(dates);
    if (!m.hasMatch()) {
      m_status->setText(tr("Study dates: write YYYYMMDD-YYYYMMDD, not '%1'.").arg(dates));
      emit finished(false, m_status->text());
      return;
    }
    q.dateFrom = m.captured(1).toStdString();
    q.dateTo = m.captured(2).isEmpty() ? q.dateFrom : m.captured(3).toStdString();
  }
  run(tr("Searching %1…").arg(qs(s.node.text())), [s, q] {
    auto found = btv::PacsClient(s.node).find(q);
    if (!found)
      return Outcome{false, qs(found.error().message), {}, {}};
    std::size_t series = 0;
    for (const btv::PacsStudy &st : found.value())
      series += st.series.size();
    return Outcome{true,
                   tr("%n studies", "", static_cast<int>(found->size())) + QStringLiteral(", ") +
                       tr("%n series", "", static_cast<int>(series)) + QLatin1Char('.'),
                   std::move(found).value(),
                   {},
                   true};
  });
}

void PacsDialog::retrieve() {
  const QList<QTreeWidgetItem *> sel = m_results->selectedItems();
  if (sel.isEmpty() || sel.front()->parent() == nullptr)
    return;
  const QString uid = sel.front()->data(0, Qt::UserRole).toString();
  const PacsSettings s = settings();
  m_token = std::make_shared<btv::CancelToken>();
  m_fraction = std::make_shared<std::atomic<double>>(0.0);
  m_cancel->setEnabled(true);
  m_progress->setValue(0);
  m_poll->start();
  run(tr("Retrieving series %1 from %2…").arg(uid, qs(s.node.text())), [s, uid, token = m_token,
                                                                        fraction = m_fraction] {
    const QString folder = s.folderFor(uid);
    const std::filesystem::path path = folder.toStdString();
    if (btv::isCompleteRetrieve(path)) {
      btv::touchRetrieve(path); // from the cache
      return Outcome{true, tr("Series %1 is in the cache.").arg(uid), {}, folder};
    }
    btv::ProgressSink sink;
    sink.cancel = token.get();
    sink.onProgress = [fraction](double f) { fraction->store(f); };
    const btv::PacsClient pacs(s.node);
    auto got = s.movePort > 0 ? pacs.move(uid.toStdString(), path, s.movePort, sink)
                              : pacs.get(uid.toStdString(), path, sink);
    if (!got)
      return Outcome{false, qs(got.error().message), {}, {}};
    btv::trimRetrieveCache(s.cacheFolder.toStdString(),
                           static_cast<std::uint64_t>(s.cacheMiB) << 20, path);
    return Outcome{
        true,
        tr("Series %1: %2 images (%3 received).").arg(uid).arg(got->expected).arg(got->received),
        {},
        folder};
  });
}

void PacsDialog::cancel() {
  if (m_token)
    m_token->cancel();
}

void PacsDialog::done() {
  const Outcome o = threads::takeResult(m_watcher);
  m_poll->stop();
  m_cancel->setEnabled(false);
  if (m_fraction && o.ok && !o.folder.isEmpty())
    m_progress->setValue(1000);
  m_token.reset();
  m_fraction.reset();
  m_echo->setEnabled(true);
  m_search->setEnabled(true);
  const QList<QTreeWidgetItem *> sel = m_results->selectedItems();
  m_retrieve->setEnabled(!sel.isEmpty() && sel.front()->parent() != nullptr);
  m_status->setText(o.ok ? o.message : tr("Failed: %1").arg(o.message));
  if (o.ok && o.search)
    showStudies(o.studies);
  emit finished(o.ok, m_status->text());
  if (o.ok && !o.folder.isEmpty())
    emit retrieved(o.folder);
}

void PacsDialog::showStudies(const std::vector<btv::PacsStudy> &studies) {
  m_results->clear();
  for (const btv::PacsStudy &st : studies) {
    auto *study = new QTreeWidgetItem(m_results);
    study->setText(0, personName(st.patientName));
    study->setText(1, qs(st.patientId));
    study->setText(2, SeriesDialog::dateTime(st.date, {}));
    study->setText(4, qs(st.description));
    study->setData(0, Qt::UserRole, qs(st.studyUid));
    for (const btv::PacsSeries &se : st.series) {
      auto *series = new QTreeWidgetItem(study);
      series->setText(0, se.number.empty() ? qs(se.seriesUid) : tr("Series %1").arg(qs(se.number)));
      series->setText(1, qs(se.modality));
      series->setText(2, SeriesDialog::dateTime(se.date, {}));
      series->setText(3, se.images >= 0 ? QString::number(se.images) : QString());
      series->setText(4, qs(se.description));
      series->setData(0, Qt::UserRole, qs(se.seriesUid));
    }
    study->setExpanded(true);
  }
  for (int c = 0; c < 4; ++c)
    m_results->resizeColumnToContents(c);
}

} // namespace btview

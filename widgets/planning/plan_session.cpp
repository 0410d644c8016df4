// SPDX-License-Identifier: MIT
#include "widgets/planning/plan_session.h"

#include <cmath>
#include <utility>

#include "widgets/document/map_document.h"
#include "widgets/planning/plan_controller.h"

namespace bd {

namespace {

QSize sizeOf(const OccupancyGrid& map) {
  return {map.width(), map.height()};
}

}  // namespace

PlanSession::PlanSession(MapDocument* document, PlanWorker::Factory factory, Policy policy,
                         QObject* parent)
    : QObject(parent),
      m_document(document),
      m_policy(policy),
      m_controller(std::make_unique<PlanController>(std::move(factory))),
      m_mapSize(sizeOf(document->map())) {
  connect(m_document, &MapDocument::cellsChanged, this, &PlanSession::onDocumentChanged);
  connect(m_document, &MapDocument::startGoalChanged, this, &PlanSession::onDocumentChanged);
  connect(m_document, &MapDocument::parametersChanged, this, &PlanSession::onDocumentChanged);
  connect(m_document, &MapDocument::mapReplaced, this, &PlanSession::onMapReplaced);
  connect(m_controller.get(), &PlanController::resultReady, this, &PlanSession::onResult);
  m_settle.setSingleShot(true);
  m_settle.setInterval(m_policy.settleMs);
  connect(&m_settle, &QTimer::timeout, this, &PlanSession::planSettled);
}

PlanSession::~PlanSession() {
  m_controller->cancel();
}

void PlanSession::setLiveMode(bool on) {
  m_liveMode = on;
  m_slowLivePlans = 0;
  emit liveModeChanged(on);
  if (on)
    requestLivePlan();
}

void PlanSession::plan() {
  m_changedSincePlan = false;
  m_askedRevision = m_revision;
  Problem problem{m_document->snapshot(), m_document->start(), m_document->goal(),
                  m_document->parameters()};
  m_controller->request(m_document->plannerName(), std::move(problem));
}

void PlanSession::cancel() {
  m_controller->cancel();
}

void PlanSession::editStarted() {
  m_editing = true;
}

void PlanSession::editFinished() {
  m_editing = false;
  if (plansOnRelease() && m_changedSincePlan)
    plan();
}

// Cells, markers or parameters: the current plan is stale; live mode plans again at once.
void PlanSession::onDocumentChanged() {
  ++m_revision;
  setStale(m_current.has_value());
  requestLivePlan();
}

// On release, only a drag's changes wait for its end: Undo, Redo and the panels' edits are one
// step each, planned at once (a new request cancels the running one: the newest wins).
void PlanSession::requestLivePlan() {
  if (m_liveMode || (plansOnRelease() && !m_editing))
    plan();
  else
    m_changedSincePlan = true;
}

// A newly opened map shows its plan at once, whatever its size; live mode follows its size.
void PlanSession::onMapReplaced() {
  ++m_revision;
  const QSize size = sizeOf(m_document->map());
  if (std::exchange(m_mapSize, size) != size && m_current) {
    m_current.reset();  // a plan of another size of map is nowhere on this one
    emit cleared();
  }
  setStale(m_current.has_value());
  const bool small = static_cast<long>(size.width()) * size.height() <= m_policy.liveMaxCells;
  m_liveMode = m_liveWanted && small;
  m_slowLivePlans = 0;
  emit liveModeChanged(m_liveMode);
  if (m_liveWanted && !small)
    emit liveHeldBackBySize(static_cast<int>(std::sqrt(m_policy.liveMaxCells)));
  plan();
}

void PlanSession::onResult(const PlanResponse& response) {
  checkLiveSpeed(response);
  m_current = response;
  m_shownRevision = m_askedRevision;
  setStale(m_shownRevision != m_revision);
  if (response.result.ok())
    m_settle.start();
  emit resultShown(response);
}

// A live re-plan slower than liveMaxMs, liveSlowPlans times in a row, turns live mode into
// on-release (the result of each one would arrive after the mouse had moved on).
void PlanSession::checkLiveSpeed(const PlanResponse& response) {
  if (!m_liveMode || response.result.status == PlanStatus::Cancelled)
    return;
  m_slowLivePlans = response.wallMs >= m_policy.liveMaxMs ? m_slowLivePlans + 1 : 0;
  if (m_slowLivePlans < m_policy.liveSlowPlans)
    return;
  m_slowLivePlans = 0;
  m_liveMode = false;
  emit liveModeChanged(false);
  emit liveHeldBackBySpeed(response.wallMs);
}

void PlanSession::setStale(bool stale) {
  if (stale == m_stale)
    return;
  m_stale = stale;
  emit staleChanged(stale);
}

}  // namespace bd

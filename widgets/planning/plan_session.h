// SPDX-License-Identifier: MIT
// The document's current plan and how it is kept current: the session asks the planning worker
// (PlanController) for plans of the document as it is now, holds the newest result (the plan the
// canvas is given to draw, the status bar, Export path and Send path read), says whether the
// document changed since that plan was asked for (stale), and applies live mode (issue #13):
// re-plan on every change for maps up to liveMaxCells while re-plans take under liveMaxMs, above
// either re-plan when a drag or stroke ends ("on release"); a change made outside a drag (Undo,
// Redo, a parameter, the robot, a menu command) plans at once in both modes (issue #26: Undo on
// the warehouse map re-plans like any other edit). It also says, debounced, when the plans
// have settled (live mode plans many times a second; the Tracking panel follows a moment later).
// Views observe it; it draws nothing.
#pragma once

#include <QObject>
#include <QSize>
#include <QTimer>
#include <memory>
#include <optional>

#include "widgets/planning/plan_request.h"
#include "widgets/planning/plan_worker.h"

namespace bd {

class MapDocument;
class PlanController;

class PlanSession : public QObject {
  Q_OBJECT

 public:
  struct Policy {
    int liveMaxCells = 1000 * 1000;
    double liveMaxMs = 50.0;
    int liveSlowPlans = 3;  // this many slow live re-plans in a row switch to on-release
    int settleMs = 250;     // planSettled this long after the last successful plan
  };

  PlanSession(MapDocument* document, PlanWorker::Factory factory, Policy policy,
              QObject* parent = nullptr);
  ~PlanSession() override;  // cancels the running plan

  PlanController* controller() const { return m_controller.get(); }

  // The newest plan's result (also a failed or cancelled one); none before the first, or after
  // the map changed its size.
  const std::optional<PlanResponse>& current() const { return m_current; }
  // The document changed (cells, markers, parameters, map) since the current plan was asked for.
  bool isStale() const { return m_stale; }

  // Live mode as applied now, and the user's choice (applied when the map is small enough).
  bool liveMode() const { return m_liveMode; }
  bool liveWanted() const { return m_liveWanted; }
  // Live mode wanted but held back (large map or slow re-plans): plans when a drag ends.
  bool plansOnRelease() const { return m_liveWanted && !m_liveMode; }
  void setLiveWanted(bool on) { m_liveWanted = on; }
  void setLiveMode(bool on);  // on: plans now

  void plan();    // the document as it is now, whatever the mode (F5)
  void cancel();  // the running and the queued plan
  // A marker drag or a tool's stroke began / ended: on release, the changes made during it wait
  // for its end, which plans when something changed.
  void editStarted();
  void editFinished();
  bool isEditing() const { return m_editing; }

 signals:
  // The current plan changed: a newest result arrived, or (cleared) the map changed its size.
  void resultShown(const bd::PlanResponse& response);
  void cleared();
  void staleChanged(bool stale);
  // The session changed live mode itself (a map opened, re-plans too slow) or setLiveMode did.
  void liveModeChanged(bool on);
  // Live mode wanted, held back: the opened map has more than liveMaxCells (`side` x `side`).
  void liveHeldBackBySize(int side);
  // Live mode turned to on-release: liveSlowPlans re-plans in a row took this long (the last).
  void liveHeldBackBySpeed(double wallMs);
  // No successful plan arrived for settleMs after the last one (debounced).
  void planSettled();

 private:
  void onDocumentChanged();
  void requestLivePlan();  // live: plans now; on release: remembers that something changed
  void onMapReplaced();
  void onResult(const PlanResponse& response);
  void checkLiveSpeed(const PlanResponse& response);
  void setStale(bool stale);

  MapDocument* m_document;
  Policy m_policy;
  std::unique_ptr<PlanController> m_controller;
  std::optional<PlanResponse> m_current;
  QSize m_mapSize;               // the document's map size, to tell a resize from a new content
  quint64 m_revision = 0;        // counts the document's changes
  quint64 m_askedRevision = 0;   // the revision the newest request planned
  quint64 m_shownRevision = 0;   // the revision the current plan planned
  bool m_stale = false;
  bool m_liveMode = true;
  bool m_liveWanted = true;
  bool m_changedSincePlan = false;  // on release: something changed during the drag
  bool m_editing = false;           // between editStarted and editFinished
  int m_slowLivePlans = 0;          // live re-plans in a row slower than liveMaxMs
  QTimer m_settle;
};

}  // namespace bd

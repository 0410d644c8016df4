// SPDX-License-Identifier: MIT
// PlanWorker applies PlanRequest::record to a Bulldozer planner: the snapshot carries the path
// construction only when asked, the path is the same either way, and the snapshot's fill is the
// planner's whole FillResult.
#include "widgets/planning/plan_worker.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "planner/map/map_io.h"
#include "tests/support/build_tree.h"

namespace bd {
namespace {

PlanResponse planOnce(PlanWorker& worker, const PlanRequest& request) {
  PlanResponse out;
  QObject::connect(
      &worker, &PlanWorker::finished, &worker, [&out](const PlanResponse& r) { out = r; },
      Qt::DirectConnection);
  worker.plan(request, StopCondition::never());
  QObject::disconnect(&worker, &PlanWorker::finished, nullptr, nullptr);
  return out;
}

TEST(PlanWorker, RecordsThePathConstructionOnlyWhenTheRequestAsks) {
  const LoadedMap m = loadMap(test::sourceDir() + "/maps/map3.yaml");
  PlanRequest request;
  request.plannerName = "bulldozer";
  request.problem = {std::make_shared<const OccupancyGrid>(m.grid), *m.start, *m.goal, {}};
  PlanWorker worker;  // the registry's real planners

  request.id = 1;
  const PlanResponse plain = planOnce(worker, request);
  ASSERT_TRUE(plain.result.ok()) << plain.result.message;
  ASSERT_TRUE(plain.result.artifacts);
  EXPECT_FALSE(plain.result.artifacts->construction.has_value());
  EXPECT_FALSE(plain.result.artifacts->fill.values.empty());
  EXPECT_EQ(plain.result.artifacts->fill.trace.size(),
            static_cast<std::size_t>(plain.result.diagnostics.at("fill_iterations")));

  request.id = 2;
  request.problem.record = true;
  const PlanResponse recorded = planOnce(worker, request);  // the same planner instance
  ASSERT_TRUE(recorded.result.artifacts);
  ASSERT_TRUE(recorded.result.artifacts->construction.has_value());
  EXPECT_EQ(recorded.result.artifacts->construction->joined.size(), recorded.result.keyPoints.size() + 2);
  EXPECT_FALSE(recorded.result.artifacts->construction->searches.empty());
  EXPECT_EQ(recorded.result.path, plain.result.path);

  request.id = 3;
  request.problem.record = false;  // and off again
  const PlanResponse again = planOnce(worker, request);
  ASSERT_TRUE(again.result.artifacts);
  EXPECT_FALSE(again.result.artifacts->construction.has_value());
}

}  // namespace
}  // namespace bd

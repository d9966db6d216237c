#pragma once
// gs-schedule/1: the time-triggered schedule of a plan (export/schedule.h) with every waypoint in
// world metres and in WGS 84, for an operator or a ground station that triggers departures on a
// common clock. schemas/schedule.schema.json; docs/export.md says how to fly it.
#include <vector>

#include "core/json_io.h"
#include "export/georeference.h"
#include "export/schedule.h"

namespace gs::exporter {

Json schedule_body(const Schedule& schedule, const std::vector<UavMission>& missions, const Georeference& geo,
                   double tolerance);

}  // namespace gs::exporter

#pragma once
// The cleared region per step, as GIS polygons: the discrete model of the plan (the certificate's
// ideal states, docs/certificate.md) replayed by gs-verify's engine (visibility/contamination.h),
// one sample per step. At step t every UAV hovers at its step-t waypoint and sees D of the cell
// under it; contamination floods every cell of E 8-connected to it through unseen cells. A feature is a maximal run of steps over
// which its cells stay clear: the region cleared at step t is the union of the features with
// step_from ≤ t ≤ step_to (a filter in QGIS), exact even where cells are recontaminated.
#include "core/formats.h"
#include "export/layers.h"
#include "export/schedule.h"
#include "visibility/detection.h"

namespace gs::exporter {

Layer cleared_layer(const visibility::DetectionSets& sets, const Schedule& schedule);

}  // namespace gs::exporter

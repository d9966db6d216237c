#include "export/cleared.h"

#include <gdal_alg.h>
#include <gdal_priv.h>

#include <map>

#include "core/error.h"
#include "core/raster_io.h"
#include "visibility/contamination.h"
#include "export/gdal_dataset.h"

namespace gs::exporter {

namespace {

struct Run {
  int from = 0, to = 0;  // steps, inclusive
  friend auto operator<=>(const Run&, const Run&) = default;
};

// GDALPolygonize of `ids` (0: none): one polygon per 4-connected region of one id, gathered per id.
std::map<int, std::unique_ptr<OGRMultiPolygon>> polygons_of(const Grid<int32_t>& ids, const GeoTransform& geo) {
  init_gdal();
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* memory = GetGDALDriverManager()->GetDriverByName("Memory");
  if (!mem || !memory) throw Error("export: GDAL has no MEM or Memory driver");
  Dataset raster(mem->Create("", ids.cols, ids.rows, 1, GDT_Int32, nullptr));
  Dataset vector(memory->Create("", 0, 0, 0, GDT_Unknown, nullptr));
  if (!raster || !vector) throw Error("export: cannot create GDAL datasets in memory: " + gdal_message("GDAL failed"));
  double gt[6] = {geo.origin_x, geo.resolution, 0, geo.origin_y, 0, -geo.resolution};
  raster->SetGeoTransform(gt);
  GDALRasterBand* band = raster->GetRasterBand(1);
  if (band->RasterIO(GF_Write, 0, 0, ids.cols, ids.rows, const_cast<int32_t*>(ids.data.data()), ids.cols, ids.rows,
                     GDT_Int32, 0, 0) != CE_None)
    throw Error("export: " + gdal_message("cannot fill the cleared raster"));
  OGRLayer* layer = vector->CreateLayer("cleared", nullptr, wkbPolygon, nullptr);
  OGRFieldDefn id("id", OFTInteger);
  layer->CreateField(&id);
  // The band masks itself (non-zero cells), so the empty cells give no polygon.
  if (GDALPolygonize(band, band, layer, 0, nullptr, nullptr, nullptr) != CE_None)
    throw Error("export: " + gdal_message("cannot polygonize the cleared region"));
  std::map<int, std::unique_ptr<OGRMultiPolygon>> out;
  layer->ResetReading();
  for (auto& f : *layer) {
    auto& multi = out[f->GetFieldAsInteger(0)];
    if (!multi) multi = std::make_unique<OGRMultiPolygon>();
    multi->addGeometry(f->GetGeometryRef());
  }
  return out;
}

}  // namespace

Layer cleared_layer(const visibility::DetectionSets& sets, const Schedule& schedule) {
  const Terrain25D& terrain = sets.terrain();
  const Grid<uint8_t>& reachable = terrain.reachable;
  const int steps = static_cast<int>(schedule.step_start.size());
  Grid<int32_t> since(reachable.cols, reachable.rows, -1);         // step from which a cell is clear
  std::vector<std::vector<std::pair<size_t, Run>>> runs_by_rank;  // rank k: the k-th run of a cell
  std::vector<uint16_t> rank(reachable.size(), 0);
  auto close_run = [&](size_t i, int to) {
    if (runs_by_rank.size() <= rank[i]) runs_by_rank.resize(rank[i] + 1);
    runs_by_rank[rank[i]++].push_back({i, Run{since.data[i], to}});
    since.data[i] = -1;
  };
  // gs-verify's replay, one sample per step with every UAV at its waypoint: exactly the discrete
  // model (contamination floods through unseen cells), incrementally.
  std::vector<Cell> cells;
  for (const UavSchedule& u : schedule.uavs)
    for (const ScheduledStep& st : u.steps) cells.push_back(terrain.geo.cell_of(st.waypoint.x, st.waypoint.y));
  sets.precompute(cells);
  visibility::ContaminationReplay replay(sets, schedule.uavs.size());
  std::vector<Point2> at(schedule.uavs.size());
  for (int t = 0; t < steps; ++t) {
    for (size_t i = 0; i < at.size(); ++i) at[i] = {schedule.uavs[i].steps[t].waypoint.x, schedule.uavs[i].steps[t].waypoint.y};
    replay.step(t, at);
    const Grid<uint8_t>& contaminated = replay.contaminated();
    for (size_t i = 0; i < reachable.size(); ++i) {
      if (!reachable.data[i]) continue;
      if (!contaminated.data[i] && since.data[i] < 0)
        since.data[i] = t;
      else if (contaminated.data[i] && since.data[i] >= 0)
        close_run(i, t - 1);
    }
  }
  for (size_t i = 0; i < reachable.size(); ++i)
    if (since.data[i] >= 0) close_run(i, steps - 1);

  Layer layer{"cleared",
              wkbMultiPolygon,
              {{"step_from", OFTInteger64},
               {"step_to", OFTInteger64},
               {"t_from", OFTReal},
               {"t_to", OFTReal},
               {"area", OFTReal}},
              {}};
  // When every UAV holds its waypoints of step t: the start of step t+1, or the mission's end.
  auto held = [&](int t) { return t + 1 < steps ? schedule.step_start[t + 1] : schedule.mission_time; };
  // A cell's second run (after a recontamination) goes in a feature of its own: merged with the
  // first runs of its neighbours the parts could share edges, which a MultiPolygon must not.
  for (const auto& runs : runs_by_rank) {
    std::map<Run, int> ids;
    std::vector<Run> by_id(1);
    Grid<int32_t> raster(reachable.cols, reachable.rows, 0);
    for (const auto& [i, run] : runs) {
      auto [it, added] = ids.emplace(run, static_cast<int>(by_id.size()));
      if (added) by_id.push_back(run);
      raster.data[i] = it->second;
    }
    std::map<Run, std::unique_ptr<OGRMultiPolygon>> by_run;
    for (auto& [id, multi] : polygons_of(raster, terrain.geo)) by_run[by_id[id]] = std::move(multi);
    for (auto& [run, multi] : by_run) {
      const double area = multi->get_Area();
      layer.features.push_back(
          {std::move(multi),
           {static_cast<long long>(run.from), static_cast<long long>(run.to), held(run.from), held(run.to), area}});
    }
  }
  return layer;
}

}  // namespace gs::exporter

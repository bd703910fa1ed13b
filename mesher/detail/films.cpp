// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/films.hpp"

#include "mesher/detail/cell_points.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "mesher/detail/vec.hpp"

namespace tessera::detail {

namespace {

using namespace vec;

int shared_vertices(const PlcPolygon& a, const PlcPolygon& b) {
  int n = 0;
  for (const Vec3& v : a.vertices)
    n += std::find(b.vertices.begin(), b.vertices.end(), v) != b.vertices.end();
  return n;
}

bool bounds(const PlcPolygon& p, int region) {
  return p.regions[0] == region || p.regions[1] == region;
}

int other_side(const PlcPolygon& p, int region) {
  return p.regions[0] == region ? p.regions[1] : p.regions[0];
}

Vec3 centroid(const PlcPolygon& p) {
  Vec3 c{0, 0, 0};
  for (const Vec3& v : p.vertices) c = c + v;
  return (1.0 / static_cast<double>(p.vertices.size())) * c;
}

/// Whether `a` rather than `b` leads: its other side is a semiconductor,
/// else a region, else it comes first.
bool leads(const Plc& plc, int a, int b, int region, const std::vector<bool>& semiconductor) {
  auto rank = [&](int p) {
    const int o = other_side(plc.polygons[p], region);
    return o < 0 ? 0 : semiconductor[o] ? 2 : 1;
  };
  return rank(a) != rank(b) ? rank(a) > rank(b) : a < b;
}

}  // namespace

std::vector<ThinFilm> find_thin_films(const Plc& plc, const std::vector<PlaneFrame>& frames,
                                      const std::vector<bool>& semiconductor_region,
                                      double max_thickness) {
  std::vector<ThinFilm> out;
  std::set<int> taken;
  for (size_t a = 0; a < plc.polygons.size(); ++a) {
    if (frames[a].axis >= 0 || taken.count(static_cast<int>(a))) continue;
    for (size_t b = a + 1; b < plc.polygons.size(); ++b) {
      if (frames[b].axis >= 0 || taken.count(static_cast<int>(b))) continue;
      if (std::abs(dot(frames[a].normal, frames[b].normal)) < 1 - 1e-12) continue;
      const PlcPolygon &pa = plc.polygons[a], &pb = plc.polygons[b];
      for (int region : pa.regions) {
        if (region < 0 || !bounds(pb, region)) continue;
        const double t = std::abs(frames[a].height(pb.vertices.front()));
        if (!(t > 0 && t < max_thickness)) continue;
        const int lead =
            leads(plc, static_cast<int>(a), static_cast<int>(b), region, semiconductor_region)
                ? static_cast<int>(a)
                : static_cast<int>(b);
        const int follow = lead == static_cast<int>(a) ? static_cast<int>(b) : static_cast<int>(a);
        const PlcPolygon &L = plc.polygons[lead], &F = plc.polygons[follow];
        // The follower's centre, dropped onto the leader, must lie over it.
        const Vec3 c = centroid(F);
        const Vec3 dropped = c - frames[lead].height(c) * frames[lead].normal;
        if (!inside_loop(frames[lead].to_plane(dropped), loops_in_plane(L, frames[lead]).front()))
          continue;
        ThinFilm film{lead, follow, region, t, {}};
        for (size_t s = 0; s < plc.polygons.size(); ++s) {
          const PlcPolygon& ps = plc.polygons[s];
          if (static_cast<int>(s) == lead || static_cast<int>(s) == follow || !bounds(ps, region))
            continue;
          if (shared_vertices(ps, L) >= 2 && shared_vertices(ps, F) >= 2)
            film.strips.push_back(static_cast<int>(s));
        }
        taken.insert(lead);
        taken.insert(follow);
        out.push_back(std::move(film));
        break;
      }
      if (taken.count(static_cast<int>(a))) break;
    }
  }
  return out;
}

LayeredInterface film_layer(const ThinFilm& film, size_t n_regions) {
  LayeredInterface li;
  li.name = "film";
  li.distances = {film.thickness};
  li.grows_into.assign(n_regions, 0);
  li.grows_into[film.region] = 1;
  li.polygons = {film.leader};
  // Every point of a film's stack lands on its follower or a strip.
  li.in_growth_side = [](const Vec3&) { return false; };
  return li;
}

}  // namespace tessera::detail

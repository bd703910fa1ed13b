// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/films.hpp"

#include "mesher/detail/cell_points.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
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

std::vector<std::vector<int>> film_bends(const Plc& plc, const std::vector<ThinFilm>& films) {
  std::vector<int> root(films.size());
  for (size_t i = 0; i < films.size(); ++i) root[i] = static_cast<int>(i);
  const std::function<int(int)> find = [&](int i) {
    return root[i] == i ? i : root[i] = find(root[i]);
  };
  for (size_t i = 0; i < films.size(); ++i)
    for (size_t j = i + 1; j < films.size(); ++j) {
      const ThinFilm &a = films[i], &b = films[j];
      if (a.region != b.region ||
          std::abs(a.thickness - b.thickness) > 1e-9 * std::max(a.thickness, b.thickness))
        continue;
      if (shared_vertices(plc.polygons[a.leader], plc.polygons[b.leader]) < 2 ||
          shared_vertices(plc.polygons[a.follower], plc.polygons[b.follower]) < 2)
        continue;
      root[find(static_cast<int>(j))] = find(static_cast<int>(i));
    }
  std::map<int, std::vector<int>> groups;
  for (size_t i = 0; i < films.size(); ++i)
    groups[find(static_cast<int>(i))].push_back(static_cast<int>(i));
  std::vector<std::vector<int>> out;
  for (auto& [first, group] : groups) out.push_back(std::move(group));
  return out;
}

std::vector<ThinFilm> find_thin_films(const Plc& plc, const std::vector<PlaneFrame>& frames,
                                      const std::vector<bool>& semiconductor_region,
                                      double max_thickness) {
  std::vector<ThinFilm> found;
  std::set<std::pair<int, int>> taken;  // (polygon, region)
  std::set<int> far_faces;              // the followers found so far
  // Whether the follower's centre, dropped onto the leader, lies over it.
  const auto over = [&](int lead, int follow) {
    const Vec3 c = centroid(plc.polygons[follow]);
    const Vec3 dropped = c - frames[lead].height(c) * frames[lead].normal;
    return inside_loop(frames[lead].to_plane(dropped),
                       loops_in_plane(plc.polygons[lead], frames[lead]).front());
  };
  for (size_t a = 0; a < plc.polygons.size(); ++a) {
    const PlcPolygon& pa = plc.polygons[a];
    for (int region : pa.regions) {
      if (region < 0 || taken.count({static_cast<int>(a), region})) continue;
      for (size_t b = a + 1; b < plc.polygons.size(); ++b) {
        const PlcPolygon& pb = plc.polygons[b];
        if (!bounds(pb, region) || taken.count({static_cast<int>(b), region})) continue;
        if (std::abs(dot(frames[a].normal, frames[b].normal)) < 1 - 1e-12) continue;
        const double t = std::abs(frames[a].height(pb.vertices.front()));
        if (!(t > 0 && t < max_thickness)) continue;
        int lead = static_cast<int>(a), follow = static_cast<int>(b);
        const auto semiconductor_side = [&](int p) {
          const int o = other_side(plc.polygons[p], region);
          return o >= 0 && semiconductor_region[o];
        };
        // A film on another's far face leads from it (stacked films),
        // unless the other face is towards a semiconductor.
        if (semiconductor_side(lead) == semiconductor_side(follow) &&
            far_faces.count(lead) != far_faces.count(follow)) {
          if (far_faces.count(follow)) std::swap(lead, follow);
        } else if (!leads(plc, lead, follow, region, semiconductor_region)) {
          std::swap(lead, follow);
        }
        if (!over(lead, follow)) continue;
        ThinFilm film{lead, follow, region, t, {}};
        // Side faces: sharing an edge with both faces, or, where a side is
        // split in two (two films meeting on a face, the thinner one's top
        // edge across it), a part on the leader and a coplanar part on the
        // follower that share an edge.
        std::vector<int> on_leader, on_follower;
        for (size_t s = 0; s < plc.polygons.size(); ++s) {
          const PlcPolygon& ps = plc.polygons[s];
          if (static_cast<int>(s) == lead || static_cast<int>(s) == follow || !bounds(ps, region))
            continue;
          const bool l = shared_vertices(ps, plc.polygons[lead]) >= 2,
                     f = shared_vertices(ps, plc.polygons[follow]) >= 2;
          if (l && f)
            film.strips.push_back(static_cast<int>(s));
          else if (l)
            on_leader.push_back(static_cast<int>(s));
          else if (f)
            on_follower.push_back(static_cast<int>(s));
        }
        for (int p : on_leader)
          for (int q : on_follower)
            if (std::abs(dot(frames[p].normal, frames[q].normal)) > 1 - 1e-12 &&
                std::abs(frames[p].height(plc.polygons[q].vertices.front())) <= 1e-9 * t &&
                shared_vertices(plc.polygons[p], plc.polygons[q]) >= 2) {
              for (int r : {p, q})
                if (std::count(film.strips.begin(), film.strips.end(), r) == 0)
                  film.strips.push_back(r);
            }
        taken.insert({lead, region});
        taken.insert({follow, region});
        far_faces.insert(follow);
        found.push_back(std::move(film));
        break;
      }
    }
  }
  // Axis-aligned films are the cells' (their faces get the same points
  // from the cell planes), but for those that bend into an oblique one,
  // and those stacked on a film kept.
  const std::vector<std::vector<int>> bends = film_bends(plc, found);
  std::vector<char> keep(bends.size(), 0);
  for (size_t g = 0; g < bends.size(); ++g)
    for (int i : bends[g])
      if (frames[found[i].leader].axis < 0) keep[g] = 1;
  for (bool more = true; more;) {
    more = false;
    std::set<int> kept_far;
    for (size_t g = 0; g < bends.size(); ++g)
      if (keep[g])
        for (int i : bends[g]) kept_far.insert(found[i].follower);
    for (size_t g = 0; g < bends.size(); ++g)
      if (!keep[g])
        for (int i : bends[g])
          if (kept_far.count(found[i].leader)) keep[g] = more = true;
  }
  std::vector<ThinFilm> out;
  for (size_t i = 0; i < found.size(); ++i)
    for (size_t g = 0; g < bends.size(); ++g)
      if (keep[g] && std::count(bends[g].begin(), bends[g].end(), static_cast<int>(i)))
        out.push_back(found[i]);
  return out;
}

LayeredInterface film_layer(const std::vector<ThinFilm>& films, const std::vector<int>& bend,
                            size_t n_regions) {
  LayeredInterface li;
  li.name = "film";
  li.distances = {films[bend.front()].thickness};
  li.grows_into.assign(n_regions, 0);
  li.grows_into[films[bend.front()].region] = 1;
  for (int i : bend) li.polygons.push_back(films[i].leader);
  // Every point of a film's stack lands on its follower or a strip.
  li.in_growth_side = [](const Vec3&) { return false; };
  return li;
}

}  // namespace tessera::detail

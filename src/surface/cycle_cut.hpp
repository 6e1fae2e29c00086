// Cutting a closed mesh along a short cycle of edges (sliver removal's last resort where a tunnel or
// a handle is thinner than the grid), and the search for such cycles beyond three edges.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "surface/crossing_guard.hpp"
#include "surface/edit_mesh.hpp"

namespace brink::surface {

// What a cut may do with the two sides of its cycle.
// What cut() did.
enum class Cut { none, cut, widened };

enum class CutSides {
  // A side of at most kSmallCutSide triangles (a bump, a vertex on three triangles) is replaced by a
  // cap over the cycle; otherwise the mesh is cut only where the cycle separates nothing, and a
  // three-edge cycle that would part the component (a neck thinner than the grid) is widened instead.
  flatten_or_tunnel,
  // Only where the cycle separates nothing (a tunnel closes, a handle parts); never a small side.
  tunnel_only,
};
constexpr std::size_t kSmallCutSide = 20;

// Cuts an EditMesh (closed, manifold, oriented) along short cycles, in the sequential pass only. A cut never
// parts a component: a cycle whose two sides would fall apart (a neck between two bodies) is left, so that a
// particle cluster keeps one surface. `owner` (the block of each vertex) grows with the vertices the cuts
// add.
class CycleCutter {
 public:
  // `guard` refuses the cuts that would make triangles cross.
  CycleCutter(EditMesh& mesh, std::vector<std::uint32_t>& owner, CrossingGuard& guard)
      : e_(mesh), owner_(owner), guard_(guard) {}

  // Cuts along `loop` (consecutive vertices, the last joined to the first, each pair an edge, no
  // vertex twice) when it is shorter than `max_perimeter` and `sides` allows: each side gets its own
  // copy of the loop and a cap over it (one triangle over three vertices, else a fan round a new
  // vertex at their mean), and the two are moved apart, each a third of the way to its side's next
  // ring of vertices. A neck's cycle of three edges (flatten_or_tunnel) is widened instead: its
  // vertices move away from the neck's axis until its edges are max_perimeter / 15 long (0.3 cells at
  // the contour's 4.5), so that its triangles are no slivers. An edit that would make triangles cross
  // others is undone. `caps` receives the new triangles; `fans` (widened) the moved ones.
  Cut cut(std::span<const std::uint32_t> loop, CutSides sides, double max_perimeter,
          std::vector<std::uint32_t>& caps);

  // From each vertex of `sources` (in that order), grows a geodesic disk along the edges up to half
  // `max_perimeter`; where its front meets itself, the two paths back to the source make a cycle, which
  // is cut when it separates nothing (tunnel_only). `component` gives each source's component and
  // `euler` each component's Euler characteristic: a component at 2 has no handle left and its
  // sources are skipped; each cut adds 2. Returns the cuts; `caps` receives their new triangles.
  std::size_t cut_tunnels(std::span<const std::uint32_t> sources, std::span<const std::uint32_t> component,
                          std::vector<long long>& euler, double max_perimeter,
                          std::vector<std::uint32_t>& caps);

 private:
  using Fans = std::vector<std::vector<std::uint32_t>>;
  bool fans_of(std::span<const std::uint32_t> loop);
  bool small_side(const Fans& fans, const Fans& other, std::span<const std::uint32_t> loop,
                  std::vector<std::uint32_t>& region);
  bool separating(std::span<const std::uint32_t> loop);
  void separate(const Fans& fans, std::span<const std::uint32_t> ends);
  bool widen(std::span<const std::uint32_t> loop, double length, std::vector<std::uint32_t>& moved);
  EditMesh::P3 ring_centre(const Fans& fans, std::span<const std::uint32_t> ends) const;
  void restore(std::span<const std::uint32_t> loop, std::size_t caps_before,
               std::vector<std::uint32_t>& caps);
  void cap(std::span<const std::uint32_t> ends, bool reversed, std::vector<std::uint32_t>& caps);
  std::uint32_t new_vertex(const EditMesh::P3& p, std::uint32_t like);
  // Whether ab is an edge of the loop: by the places mark_loop() gave its vertices (one loop at a time).
  bool loop_edge(std::span<const std::uint32_t> loop, std::uint32_t a, std::uint32_t b) const;
  void mark_loop(std::span<const std::uint32_t> loop);
  void ordered_ring(std::uint32_t v, std::vector<std::uint32_t>& ring);

  EditMesh& e_;
  std::vector<std::uint32_t>& owner_;
  CrossingGuard& guard_;
  Fans left_, right_;
  std::vector<std::uint32_t> fan_, scratch_, region_, queue_[2], edited_;
  Fans saved_fans_;  // per loop vertex before the cut: its triangles and position, to undo it
  std::vector<EditMesh::P3> saved_positions_;
  std::vector<std::uint32_t> side_;  // per triangle: 2 * the stamp_ of the search that reached it + its side
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> killed_, copy_;  // the cut being made: the side it removed, or the copies
  // The disk searches: per vertex its distance, parent and the search that reached / added it, and
  // where its ring lies in the flat arrays below (while ring_known_).
  struct Node {  // one record of 32 bytes, so that a step reads one cache line per vertex
    double dist = 0.0;
    std::uint32_t parent = 0, reached = 0, added = 0;
    std::uint32_t slot = 0;  // its place in the front, while reached and not added
    std::uint32_t ring_first = 0, ring_count = 0;
  };
  std::vector<Node> node_;
  std::vector<std::uint32_t> ancestor_;  // per vertex: the search whose loop's first path holds it
  // The front: a binary min-heap by (distance, vertex), the distance kept in the entry so that a
  // comparison reads no vertex's record.
  struct FrontEntry {
    double dist;
    std::uint32_t vertex;
  };
  std::vector<FrontEntry> front_;
  std::uint32_t search_ = 0;
  // The vertices of the loops whose cut a search tried and did not make (parting or crossing), and
  // whether the last cut() got as far as the separation test: a loop found again from another
  // source is not tried again.
  std::vector<std::uint8_t> tried_, covered_;  // covered: within kCover of a source searched
  std::vector<std::uint8_t> cleared_;          // per vertex: cleared as a source (cut_tunnels' mark)
  std::vector<std::uint32_t> near_;            // a disk search's vertices within its clearing reach
  // The vertices' ordered rings and the lengths of the edges to them, in flat arrays (Node::ring_first);
  // two arrays, not one of pairs: 12 bytes an entry instead of 16 (most of a 20M frame's vertices).
  std::vector<std::uint32_t> ring_vertex_;
  std::vector<double> ring_length_;
  std::vector<std::uint8_t> ring_known_;
  // Per vertex (kLoopPlaces * the loop_stamp_ of the loop that holds it) + its place there.
  static constexpr std::uint32_t kLoopPlaces = 256;
  std::vector<std::uint32_t> loop_place_;
  std::uint32_t loop_stamp_ = 0;
  bool marked_ = false;  // loop_place_ holds the loop being cut (under kLoopPlaces, no vertex twice)
  bool tested_ = false;
};

}  // namespace brink::surface

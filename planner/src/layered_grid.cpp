#include "rigorpush/planner/layered_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>

#include <sys/mman.h>

namespace rp::planner {

using geom::Pose;

// ---- the graph ----------------------------------------------------------------

LayeredGrid::LayeredGrid(const ValidityChecker& checker, double width, double height, const PlanParams& params,
                         double heading0)
    : heading0_(heading0) {
  const double d = params.grid_spacing;
  if (!(d > 0.0) || !std::isfinite(d)) throw std::invalid_argument("grid_spacing must be a positive number of px");
  const double a = params.angle_step;
  if (!std::isfinite(a) || a < 0.0) throw std::invalid_argument("angle_step must be a non-negative angle");
  if (a > 0.0 && a < 2 * geom::kPi - 1e-9) {
    const double n = 2 * geom::kPi / a;
    layers_ = static_cast<int>(std::lround(n));
    if (std::abs(n - layers_) > 1e-6) {
      throw std::invalid_argument("angle_step " + std::to_string(geom::rad_to_deg(a)) +
                                  "° does not divide 360° into whole layers");
    }
    step_ = a;
    heading0_ = 0.0;
  }
  layout_.spacing = d;
  layout_.nx = static_cast<int>(std::floor(width / d + 1e-9)) + 1;
  layout_.ny = static_cast<int>(std::floor(height / d + 1e-9)) + 1;
  const std::uint64_t total = static_cast<std::uint64_t>(layout_.cells()) * static_cast<std::uint64_t>(layers_);
  if (total > kMaxVertices) {
    throw std::invalid_argument("graph of " + std::to_string(total) + " vertices (" + std::to_string(layout_.nx) + "x" +
                                std::to_string(layout_.ny) + "x" + std::to_string(layers_) + ") exceeds the limit of " +
                                std::to_string(kMaxVertices) + "; raise grid_spacing or angle_step");
  }
  flags_.assign(total, 0);
  // With two layers, turning "down" from layer 1 would be a clockwise half
  // turn that a pose pair cannot express; only counter-clockwise edges exist.
  const double rotate_by = layers_ > 1 ? step_ : 0.0;
  for (int k = 0; k < layers_; ++k) {
    std::uint8_t* layer = flags_.data() + static_cast<std::size_t>(k) * layout_.cells();
    checker.classify_layer(layout_, heading(k), rotate_by, layer);
    for (std::size_t c = 0; c < layout_.cells(); ++c) free_vertices_ += (layer[c] & kCellFree) ? 1 : 0;
  }
  static constexpr double kDirX[4] = {1, 0, -1, 0}, kDirY[4] = {0, 1, 0, -1};  // east, north, west, south
  push_mask_.assign(static_cast<std::size_t>(layers_), 0);
  for (int k = 0; k < layers_; ++k) {
    for (int dir = 0; dir < 4; ++dir) {
      if (checker.push_allowed(heading(k), geom::Vec2{kDirX[dir], kDirY[dir]} * d)) {
        push_mask_[static_cast<std::size_t>(k)] |= static_cast<std::uint8_t>(1u << dir);
      }
    }
  }
}

double LayeredGrid::heading(int layer) const { return layers_ == 1 ? heading0_ : geom::wrap_angle(layer * step_); }

double LayeredGrid::layer_coordinate(double theta) const {
  const double u = geom::wrap_angle(theta);
  return (u < 0 ? u + 2 * geom::kPi : u) / step_;
}

int LayeredGrid::layer_of(double theta) const {
  if (layers_ == 1) return std::abs(geom::wrap_angle(theta - heading0_)) < 1e-9 ? 0 : -1;
  const int nearest = static_cast<int>(std::lround(layer_coordinate(theta))) % layers_;
  return std::abs(geom::wrap_angle(theta - nearest * step_)) < 1e-9 ? nearest : -1;
}

// ---- the search -----------------------------------------------------------------

LayeredGridPlanner::LayeredGridPlanner(std::shared_ptr<const ValidityChecker> checker, double width, double height,
                                       PlanParams params, GridSearch search)
    : Planner(std::move(checker)), width_(width), height_(height), params_(params), search_(search) {}

namespace {

// A state is (layer, vertex, direction of the last push): east, north, west,
// south, or kNoDir. Rotations go up (CCW, layer + 1) and down (CW, layer − 1).
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
constexpr int kNoDir = 4;  // after a rotation or at the start: the next translation is a new push
constexpr int kDirs = 5;

bool better(double c1, std::uint32_t t1, double c2, std::uint32_t t2) {
  if (!std::isfinite(c2)) return c1 < c2;
  if (std::abs(c1 - c2) > 1e-9 * std::max(1.0, std::abs(c2))) return c1 < c2;
  return t1 < t2;
}

// A search state's label. link packs: visited, settled, joined from the
// start, and the predecessor (a state, or the start join's index). The move
// into a state needs no bits: its direction is part of the state, and a
// layer change shows in the two states' layers.
struct Slot {
  double cost;
  std::uint32_t turns;
  std::uint32_t link;
};
constexpr std::uint32_t kVisited = 1u << 31;
constexpr std::uint32_t kSettled = 1u << 30;
constexpr std::uint32_t kFromStart = 1u << 29;
constexpr std::uint32_t kParentMask = kFromStart - 1;
static_assert(LayeredGrid::kMaxVertices * kDirs <= kParentMask, "state index must fit the link");

// Zeroed slots straight from mmap: pages the search never touches cost
// nothing, and huge pages (where the kernel allows) cut the faults of a
// search that touches them all.
class SlotArray {
 public:
  explicit SlotArray(std::size_t n) : bytes_(std::max<std::size_t>(1, n) * sizeof(Slot)) {
    void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    madvise(p, bytes_, MADV_HUGEPAGE);
    slots_ = static_cast<Slot*>(p);
  }
  ~SlotArray() { munmap(slots_, bytes_); }
  SlotArray(const SlotArray&) = delete;
  SlotArray& operator=(const SlotArray&) = delete;
  Slot& operator[](std::size_t i) { return slots_[i]; }
  const Slot& operator[](std::size_t i) const { return slots_[i]; }

 private:
  std::size_t bytes_;
  Slot* slots_ = nullptr;
};

// A*: a binary heap on (g + h, turns).
class HeapFrontier {
 public:
  void push(std::uint32_t s, double key, double /*g*/, std::uint32_t turns) { heap_.push(Item{key, turns, s}); }
  bool pop(std::uint32_t& s, double& key) {
    if (heap_.empty()) return false;
    s = heap_.top().state;
    key = heap_.top().key;
    heap_.pop();
    return true;
  }

 private:
  struct Item {
    double key;
    std::uint32_t turns;
    std::uint32_t state;
  };
  struct Worse {
    bool operator()(const Item& a, const Item& b) const { return better(b.key, b.turns, a.key, a.turns); }
  };
  std::priority_queue<Item, std::vector<Item>, Worse> heap_;
};

// Dijkstra: every edge costs at least `width` (min(1, rotation_cost)), so no
// state in the bucket [k·width, (k+1)·width) can improve another in the same
// bucket, and a bucket's states are final in any order. A ring of buckets
// spanning the largest edge replaces the heap's log factor.
class BucketFrontier {
 public:
  BucketFrontier(double width, double max_edge)
      : width_(width), ring_(static_cast<std::size_t>(std::ceil(max_edge / width)) + 2) {}
  void push(std::uint32_t s, double /*key*/, double g, std::uint32_t /*turns*/) {
    const auto b = static_cast<std::uint64_t>(std::floor(g / width_ + 1e-9));
    if (size_ == 0 || b < current_) current_ = b;
    ring_[b % ring_.size()].push_back(Entry{s, b});
    ++size_;
  }
  bool pop(std::uint32_t& s, double& key) {
    while (size_ > 0) {
      auto& bucket = ring_[current_ % ring_.size()];
      while (!bucket.empty()) {
        const Entry e = bucket.back();
        if (e.bucket != current_) break;  // cannot happen: the ring spans every live bucket
        bucket.pop_back();
        --size_;
        s = e.state;
        key = static_cast<double>(current_) * width_;
        return true;
      }
      ++current_;
    }
    return false;
  }

 private:
  struct Entry {
    std::uint32_t state;
    std::uint64_t bucket;
  };
  double width_;
  std::vector<std::vector<Entry>> ring_;
  std::uint64_t current_ = 0;
  std::size_t size_ = 0;
};

// Grid direction of a translation a -> b, or -1 if not along an axis.
int axis_dir(const Pose& a, const Pose& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::abs(dy) < 1e-9 && std::abs(dx) > 1e-9) return dx > 0 ? 0 : 2;
  if (std::abs(dx) < 1e-9 && std::abs(dy) > 1e-9) return dy > 0 ? 1 : 3;
  return -1;
}

// A checked join between the start or goal pose and one grid vertex.
struct Join {
  int layer = 0;
  std::size_t cell = 0;
  std::vector<Pose> poses;  // start -> vertex, or vertex -> goal
  double cost = 0.0;
  std::uint32_t pushes = 0;  // translations among the poses
  int first_dir = -1;        // grid direction of the first piece if it is an axis translation, else -1
  int last_dir = kNoDir;     // same for the last piece (kNoDir if a rotation or off-axis)
};

void describe(Join& j, const PlanParams& params) {
  const PathTotals t = path_totals(j.poses, params);
  j.cost = t.cost;
  j.pushes = static_cast<std::uint32_t>(t.segments);
  if (j.poses.size() >= 2) {
    const Pose &a = j.poses[0], &b = j.poses[1];
    j.first_dir = moves(a, b) ? axis_dir(a, b) : -1;  // a join that turns first continues no push
    const Pose &y = j.poses[j.poses.size() - 2], &z = j.poses.back();
    const int ld = moves(y, z) ? axis_dir(y, z) : kNoDir;
    j.last_dir = ld < 0 ? kNoDir : ld;
  }
}

// Vertices a pose can join: the corners of its grid cell (or the vertex it
// sits on) in the layer(s) nearest its heading, each with a checked motion.
std::vector<Join> joins(const ValidityChecker& checker, const LayeredGrid& grid, const Pose& p, bool from_pose,
                        const PlanParams& params) {
  const GridLayout& g = grid.layout();
  const double d = g.spacing;
  std::vector<int> layers;
  const int exact = grid.layer_of(p.theta);
  if (exact >= 0) {
    layers.push_back(exact);
  } else if (grid.layers() > 1) {
    const int lo = static_cast<int>(std::floor(grid.layer_coordinate(p.theta))) % grid.layers();
    layers = {lo, (lo + 1) % grid.layers()};
  } else {
    layers.push_back(0);
  }
  std::vector<std::pair<int, int>> corners;
  const double fi = p.x / d, fj = p.y / d;
  const int i0 = static_cast<int>(std::floor(fi + 1e-9)), j0 = static_cast<int>(std::floor(fj + 1e-9));
  const bool on_i = std::abs(fi - std::round(fi)) < 1e-9, on_j = std::abs(fj - std::round(fj)) < 1e-9;
  for (int di = 0; di <= (on_i ? 0 : 1); ++di) {
    for (int dj = 0; dj <= (on_j ? 0 : 1); ++dj) corners.emplace_back(i0 + di, j0 + dj);
  }
  std::vector<Join> out;
  auto add_layer = [&](int layer) {
    for (const auto& [i, j] : corners) {
      if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) continue;
      const std::size_t cell = g.index(i, j);
      if (!(grid.flags(layer, cell) & kCellFree)) continue;
      const Pose v = grid.vertex_pose(layer, cell);
      auto poses = from_pose ? pushable_motion(checker, p, v) : pushable_motion(checker, v, p);
      if (!poses) continue;
      Join jn;
      jn.layer = layer;
      jn.cell = cell;
      jn.poses = std::move(*poses);
      describe(jn, params);
      out.push_back(std::move(jn));
    }
  };
  for (int layer : layers) add_layer(layer);
  // A pose between layers whose nearest headings M cannot be pushed at (a
  // re-plan from where a stalled M stands) may turn further, to any layer
  // from which it can reach the grid.
  if (out.empty() && exact < 0 && grid.layers() > 2) {
    for (int layer = 0; layer < grid.layers(); ++layer) {
      if (std::find(layers.begin(), layers.end(), layer) == layers.end()) add_layer(layer);
    }
  }
  return out;
}

/// The best complete path so far: a direct motion (state -1) or through the
/// grid to a goal join.
struct Best {
  double cost = std::numeric_limits<double>::infinity();
  std::uint32_t turns = 0;
  std::int64_t state = -1;
  std::size_t goal = 0;
};

/// One Dijkstra or A* search of the layered grid from the start joins to
/// the goal joins; states are (layer, cell, direction of the last push).
class Search {
 public:
  Search(const LayeredGrid& grid, const std::vector<Join>& starts, const std::vector<Join>& goals, double rc,
         GridSearch kind, Best best, Termination& budget, PlanResult& r)
      : grid_(grid),
        g_(grid.layout()),
        ncell_(g_.cells()),
        nlayer_(grid.layers()),
        starts_(starts),
        goals_(goals),
        rc_(rc),
        kind_(kind),
        best_(best),
        budget_(budget),
        r_(r),
        // One slot per state, zeroed lazily by the kernel: a search that
        // touches few states (A*) touches few pages.
        slots_(ncell_ * static_cast<std::size_t>(nlayer_) * kDirs) {}

  /// False when the budget ran out (r_ says so).
  template <typename Frontier>
  bool run(Frontier& frontier);
  const Best& best() const { return best_; }
  /// The poses from the start join through the grid to the best goal join.
  std::vector<Pose> path() const;

 private:
  std::uint32_t state_of(int layer, std::size_t cell, int dir) const {
    return static_cast<std::uint32_t>((static_cast<std::size_t>(layer) * ncell_ + cell) * kDirs +
                                      static_cast<std::size_t>(dir));
  }
  double heuristic(int layer, std::size_t cell) const;
  /// from: the predecessor state, or with kFromStart the start join's index.
  template <typename Frontier>
  void relax(std::uint32_t s, double cost, std::uint32_t turns, std::uint32_t from, int layer, std::size_t cell,
             Frontier& frontier);
  /// A settled state: the goal joins it reaches, then its neighbours.
  template <typename Frontier>
  void expand(std::uint32_t s, Frontier& frontier);

  const LayeredGrid& grid_;
  const GridLayout& g_;
  std::size_t ncell_;
  int nlayer_;
  const std::vector<Join>& starts_;
  const std::vector<Join>& goals_;
  double rc_;
  GridSearch kind_;
  Best best_;
  Termination& budget_;
  PlanResult& r_;
  SlotArray slots_;
};

double Search::heuristic(int layer, std::size_t cell) const {
  // A*'s heuristic: to reach the goal through one of its joins costs at least
  // the grid distance to that vertex, the layer changes to its layer, and the
  // join itself; the minimum over joins is consistent.
  if (kind_ == GridSearch::kDijkstra) return 0.0;
  const int i = g_.column(cell), j = g_.row(cell);
  double h = std::numeric_limits<double>::infinity();
  for (const Join& jn : goals_) {
    const int gi = g_.column(jn.cell), gj = g_.row(jn.cell);
    int dl = std::abs(layer - jn.layer);
    dl = nlayer_ == 2 ? dl : std::min(dl, nlayer_ - dl);
    h = std::min(h, std::abs(i - gi) + std::abs(j - gj) + rc_ * dl + jn.cost);
  }
  return std::isfinite(h) ? h : 0.0;
}

template <typename Frontier>
void Search::relax(std::uint32_t s, double cost, std::uint32_t turns, std::uint32_t from, int layer, std::size_t cell,
                   Frontier& frontier) {
  Slot& slot = slots_[s];
  if ((slot.link & kVisited) && !better(cost, turns, slot.cost, slot.turns)) return;
  slot.cost = cost;
  slot.turns = turns;
  slot.link = kVisited | from;
  frontier.push(s, cost + heuristic(layer, cell), cost, turns);
}

template <typename Frontier>
bool Search::run(Frontier& frontier) {
  for (std::size_t k = 0; k < starts_.size(); ++k) {
    const Join& jn = starts_[k];
    relax(state_of(jn.layer, jn.cell, jn.last_dir), jn.cost, jn.pushes, kFromStart | static_cast<std::uint32_t>(k),
          jn.layer, jn.cell, frontier);
  }
  std::uint32_t s = 0;
  double key = 0.0;
  while (frontier.pop(s, key)) {
    Slot& slot = slots_[s];
    if (slot.link & kSettled) continue;  // an older entry of a state already expanded
    const std::size_t vertex = s / kDirs;
    const int layer = static_cast<int>(vertex / ncell_);
    const std::size_t cell = vertex % ncell_;
    if (std::isfinite(best_.cost)) {
      // key bounds every path still in the frontier from below.
      if (key > best_.cost + 1e-9 * std::max(1.0, best_.cost)) break;
      const double f_here = slot.cost + heuristic(layer, cell);
      if (!better(f_here, slot.turns, best_.cost, best_.turns)) continue;  // cannot beat the best
    }
    if (budget_.tick()) {
      r_.code = PlanError::kBudgetExhausted;
      r_.error = "planning budget exhausted after " + std::to_string(r_.expanded) + " states";
      return false;
    }
    slot.link |= kSettled;
    ++r_.expanded;
    expand(s, frontier);
  }
  return true;
}

template <typename Frontier>
void Search::expand(std::uint32_t s, Frontier& frontier) {
  const Slot& slot = slots_[s];
  const int dir = static_cast<int>(s % kDirs);
  const std::size_t vertex = s / kDirs;
  const int layer = static_cast<int>(vertex / ncell_);
  const std::size_t cell = vertex % ncell_;
  const double g_here = slot.cost;
  const std::uint32_t turns_here = slot.turns;
  for (std::size_t k = 0; k < goals_.size(); ++k) {
    const Join& jn = goals_[k];
    if (jn.layer != layer || jn.cell != cell) continue;
    const std::uint32_t extra_turns = jn.pushes - (jn.pushes > 0 && jn.first_dir == dir ? 1u : 0u);
    if (better(g_here + jn.cost, turns_here + extra_turns, best_.cost, best_.turns)) {
      best_ = Best{g_here + jn.cost, turns_here + extra_turns, s, k};
    }
  }
  const std::uint8_t f = grid_.flags(layer, cell);
  const int i = g_.column(cell), j = g_.row(cell);
  const bool edge[4] = {(f & kEdgeEast) != 0, (f & kEdgeNorth) != 0,
                        i > 0 && (grid_.flags(layer, g_.index(i - 1, j)) & kEdgeEast),
                        j > 0 && (grid_.flags(layer, g_.index(i, j - 1)) & kEdgeNorth)};
  const std::uint8_t pushable = grid_.push_mask(layer);
  for (int k = 0; k < 4; ++k) {
    if (!edge[k] || !(pushable & (1u << k))) continue;
    const std::size_t next = g_.index(i + kDx[k], j + kDy[k]);
    relax(state_of(layer, next, k), g_here + 1.0, turns_here + (dir != k ? 1u : 0u), s, layer, next, frontier);
  }
  if (nlayer_ > 1) {
    if (f & kRotateNext) {
      const int up = (layer + 1) % nlayer_;
      relax(state_of(up, cell, kNoDir), g_here + rc_, turns_here, s, up, cell, frontier);
    }
    const int down = (layer + nlayer_ - 1) % nlayer_;
    if (nlayer_ > 2 && (grid_.flags(down, cell) & kRotateNext)) {
      relax(state_of(down, cell, kNoDir), g_here + rc_, turns_here, s, down, cell, frontier);
    }
  }
}

std::vector<Pose> Search::path() const {
  std::vector<Pose> rev;
  std::uint32_t s = static_cast<std::uint32_t>(best_.state);
  while (true) {
    const std::size_t vertex = s / kDirs;
    rev.push_back(grid_.vertex_pose(static_cast<int>(vertex / ncell_), vertex % ncell_));
    if (slots_[s].link & kFromStart) break;
    s = slots_[s].link & kParentMask;
  }
  const Join& sj = starts_[slots_[s].link & kParentMask];
  std::vector<Pose> poses(sj.poses.begin(), sj.poses.end());
  poses.insert(poses.end(), rev.rbegin() + 1, rev.rend());
  const Join& gj = goals_[best_.goal];
  poses.insert(poses.end(), gj.poses.begin(), gj.poses.end());
  return poses;
}

/// Only a short direct motion competes with the grid (start and goal within
/// one cell's diagonal); longer routes are the grid's, rectilinear as the
/// thesis's.
std::optional<Join> direct_motion(const ValidityChecker& checker, const Pose& start, const Pose& goal,
                                  const PlanParams& params) {
  const bool near = (goal.position() - start.position()).norm() <= std::sqrt(2.0) * params.grid_spacing + 1e-9;
  auto poses = near ? pushable_motion(checker, start, goal) : std::nullopt;
  if (!poses) return std::nullopt;
  Join jn;
  jn.poses = std::move(*poses);
  describe(jn, params);
  return jn;
}

}  // namespace

void LayeredGridPlanner::solve(const Pose& start, const Pose& goal, Termination& budget, PlanResult& r) {
  const Stopwatch clock;
  // The bound the Dijkstra bucket ring needs (max edge / min edge buckets);
  // the graph itself does not care.
  const double rc = params_.rotation_cost;
  if (!(rc >= scenario::PlannerSpec::kMinRotationCost && rc <= scenario::PlannerSpec::kMaxRotationCost)) {
    r.code = PlanError::kBadRequest;
    r.error = "rotation_cost " + std::to_string(rc) + " is outside [" +
              std::to_string(scenario::PlannerSpec::kMinRotationCost) + ", " +
              std::to_string(scenario::PlannerSpec::kMaxRotationCost) + "]";
    return;
  }
  std::optional<LayeredGrid> built;
  try {
    built.emplace(*checker_, width_, height_, params_, start.theta);
  } catch (const std::invalid_argument& e) {
    r.code = PlanError::kBadRequest;
    r.error = e.what();
    return;
  }
  const LayeredGrid& grid = *built;
  r.build_ms = clock.ms();
  r.vertices = grid.free_vertices();

  const std::vector<Join> starts = joins(*checker_, grid, start, true, params_);
  const std::vector<Join> goals = joins(*checker_, grid, goal, false, params_);
  const std::optional<Join> direct = direct_motion(*checker_, start, goal, params_);
  Best best;
  if (direct) best = Best{direct->cost, direct->pushes, -1, 0};

  Search search(grid, starts, goals, rc, search_, best, budget, r);
  bool finished = false;
  if (search_ == GridSearch::kAStar) {
    HeapFrontier frontier;
    finished = search.run(frontier);
  } else {
    BucketFrontier frontier(std::min(1.0, rc), std::max(1.0, rc));
    finished = search.run(frontier);
  }
  if (!finished) return;

  if (!std::isfinite(search.best().cost)) {
    r.code = PlanError::kUnreachable;
    r.error = "goal unreachable: no collision-free path for M' in the layered grid (spacing " +
              std::to_string(grid.layout().spacing) + " px, " + std::to_string(grid.layers()) + " layers)";
    if (starts.empty()) r.error += "; the start joins no grid vertex";
    if (goals.empty()) r.error += "; the goal joins no grid vertex";
    return;
  }
  r.poses = search.best().state < 0 ? direct->poses : search.path();
  r.ok = true;
  finalize_path(r, params_);
}

}  // namespace rp::planner

// Unit tests of the kernels: local solve, detection against brute force, colouring.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "helpers.hpp"
#include "kernels/common/search.hpp"
#include "kernels/grains/detect.hpp"
#include "kernels/grains/neighbours.hpp"
#include "kernels/grains/nscd.hpp"

namespace talus {
namespace {

// Uniform numbers in [0, 1) from a fixed seed (an LCG: the same on every platform).
struct Lcg {
  unsigned long long s;
  double operator()() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * 0x1.0p-53;
  }
};

TEST(LocalSolve, SeparatingStickingSliding) {
  double rn, rt;
  local_solve(2, 0, 0, 3, 0.5, 1.0, 0.5, rn, rt);  // moving apart: no impulse
  EXPECT_EQ(rn, 0);
  EXPECT_EQ(rt, 0);
  local_solve(2, 0, 0, 3, -1.0, 0.3, 0.5, rn, rt);  // stick: U = 0
  EXPECT_NEAR(2 * rn, 1.0, 1e-15);
  EXPECT_NEAR(3 * rt, -0.3, 1e-15);
  local_solve(2, 0, 0, 3, -1.0, 3.0, 0.5, rn, rt);  // slide: |Rt| = mu Rn, opposite to U_t
  EXPECT_NEAR(rn, 0.5, 1e-15);
  EXPECT_NEAR(rt, -0.25, 1e-15);
  EXPECT_GT(3.0 + 3 * rt, 0);  // still sliding forward
}

TEST(LocalSolve, CoupledDelassusSatisfiesTheLaw) {
  // Random symmetric positive definite W and free velocities: check the law holds.
  Lcg uniform{99};
  auto rnd = [&]() { return uniform() - 0.5; };
  for (int trial = 0; trial < 2000; ++trial) {
    double a = 1 + rnd(), b = 0.3 * rnd(), c = 1 + rnd();
    double wnn = a * a + b * b, wnt = b * (a + c), wtt = c * c + b * b;
    double xin = rnd(), xit = 2 * rnd(), mu = 0.1 + std::fabs(rnd());
    double rn, rt;
    local_solve(wnn, wnt, wnt, wtt, xin, xit, mu, rn, rt);
    double un = xin + wnn * rn + wnt * rt, ut = xit + wnt * rn + wtt * rt;
    EXPECT_GE(rn, 0);
    EXPECT_GE(un, -1e-12);
    EXPECT_NEAR(un * rn, 0, 1e-12);
    EXPECT_LE(std::fabs(rt), mu * rn + 1e-12);
    if (std::fabs(ut) > 1e-10) {
      EXPECT_NEAR(rt, -mu * rn * (ut > 0 ? 1 : -1), 1e-10) << trial;
    }
  }
}

// 400 lines of 1-3 disks scattered over a 0.2 m square, overlapping at random.
std::vector<BodySpec> scattered_lines(Lcg& rnd) {
  std::vector<BodySpec> b;
  for (int i = 0; i < 400; ++i) b.push_back(test::line(rnd() * 0.2, rnd() * 0.2, 1 + i % 3, 0.004 + 0.002 * rnd(), 6.3 * rnd()));
  return b;
}

// Wrong answers of lower_bound_near over every (want, guess) pair, or of lower_bound over
// every want (near false), against std::lower_bound's indices in expect. A free function:
// nvcc takes no device lambda inside a test body (a private member function).
int count_wrong(const key_v& kv, int n, const key_v& wv, const int_v& gv, const int_v& expect, bool near) {
  const int nw = int(wv.extent(0)), ng = near ? int(gv.extent(0)) : 1;
  int wrong = 0;
  Kokkos::parallel_reduce(
      "Search::count_wrong", range_t(0, nw * ng),
      KOKKOS_LAMBDA(int t, int& bad) {
        const int w = t / ng;
        const int got = near ? lower_bound_near(kv, n, wv(w), gv(t % ng)) : lower_bound(kv, n, wv(w));
        bad += got != expect(w);
      },
      wrong);
  return wrong;
}

// The warm start and the kept colours find each contact's key in the last sub-step's
// sorted list from a guess: the index must be std::lower_bound's for every key (present,
// repeated, absent, below and above all) and every guess, in and out of range.
TEST(Search, LowerBoundNearIsTheLowerBoundFromAnyGuess) {
  Lcg rnd{11};
  for (int n : {0, 1, 2, 3, 17, 256, 1000}) {
    std::vector<long long> keys;
    long long k = -5;
    for (int i = 0; i < n; ++i) keys.push_back(k += int(rnd() * 4));  // gaps 0-3: repeats too
    std::vector<long long> wants{-100, keys.empty() ? 0 : keys.back() + 7};
    for (long long w = -6; w <= k + 1; ++w) wants.push_back(w);
    std::vector<int> guesses{-3, 0, n / 2, n - 1, n, n + 4};
    for (int i = 0; i < 20; ++i) guesses.push_back(int(rnd() * n));
    key_v kv("keys", std::max(n, 1)), wv("wants", wants.size());
    int_v gv("guesses", guesses.size()), expect("expect", wants.size());
    auto kh = Kokkos::create_mirror_view(kv);
    auto wh = Kokkos::create_mirror_view(wv);
    auto gh = Kokkos::create_mirror_view(gv);
    auto eh = Kokkos::create_mirror_view(expect);
    for (int i = 0; i < n; ++i) kh(i) = keys[i];
    for (size_t i = 0; i < wants.size(); ++i) {
      wh(i) = wants[i];
      eh(i) = int(std::lower_bound(keys.begin(), keys.end(), wants[i]) - keys.begin());
    }
    for (size_t i = 0; i < guesses.size(); ++i) gh(i) = guesses[i];
    Kokkos::deep_copy(kv, kh);
    Kokkos::deep_copy(wv, wh);
    Kokkos::deep_copy(gv, gh);
    Kokkos::deep_copy(expect, eh);
    EXPECT_EQ(count_wrong(kv, n, wv, gv, expect, true), 0) << "n = " << n;
    EXPECT_EQ(count_wrong(kv, n, wv, gv, expect, false), 0) << "n = " << n;
  }
}

// Contacts of the new sorted list not at their old place, or not found (a kept contact
// reported new, a new one given an old index): find_previous against std::lower_bound.
int count_misplaced(const key_v& old_keys, int on, const key_v& keys, int n, const int_v& expect) {
  int wrong = 0;
  Kokkos::parallel_reduce(
      "Search::count_misplaced", range_t(0, n),
      KOKKOS_LAMBDA(int k, int& bad) { bad += find_previous(old_keys, on, keys(k), k, n) != expect(k); }, wrong);
  return wrong;
}

// Two sub-steps' contact lists (unique sorted keys) differ by contacts made and broken,
// a few or most: every new contact finds its old index, and a new contact finds none.
TEST(Search, FindPreviousFindsKeptContactsOnly) {
  Lcg rnd{5};
  for (int on : {0, 1, 40, 3000})
    for (double kept : {0.0, 0.5, 0.98}) {
      std::vector<long long> old_keys, keys;
      long long k = 0;
      for (int i = 0; i < on; ++i) {
        old_keys.push_back(k += 1 + int(rnd() * 3));
        if (rnd() < kept) keys.push_back(k);
        if (rnd() < 0.1) keys.push_back(++k);  // made in between: absent from the old list
      }
      for (int i = 0; i < 5; ++i) keys.push_back(k += 2);  // made beyond the old list's end
      const int n = int(keys.size());
      key_v ov("old", std::max(on, 1)), kv("keys", n);
      int_v expect("expect", n);
      auto oh = Kokkos::create_mirror_view(ov);
      auto kh = Kokkos::create_mirror_view(kv);
      auto eh = Kokkos::create_mirror_view(expect);
      for (int i = 0; i < on; ++i) oh(i) = old_keys[i];
      for (int i = 0; i < n; ++i) {
        kh(i) = keys[i];
        auto it = std::lower_bound(old_keys.begin(), old_keys.end(), keys[i]);
        eh(i) = it != old_keys.end() && *it == keys[i] ? int(it - old_keys.begin()) : -1;
      }
      Kokkos::deep_copy(ov, oh);
      Kokkos::deep_copy(kv, kh);
      Kokkos::deep_copy(expect, eh);
      EXPECT_EQ(count_misplaced(ov, on, kv, n, expect), 0) << "old " << on << " kept " << kept;
    }
}

TEST(Detect, MatchesBruteForceAndIsSorted) {
  Lcg rnd{7};
  std::vector<BodySpec> b = scattered_lines(rnd);
  Engine e(test::settings(0, -9.81, 0.9, 0.3));
  std::vector<SegmentSpec> walls{{0, 0, 0.2, 0, 1, false}, {0, 0, 0, 0.2, 1, false}};
  e.build(b, walls);
  Detector det;
  Contacts c;
  const double alert = 0.001;
  det.run(e.bodies, e.disks, e.segments, e.materials, alert, c);
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.x);
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.radius);
  auto body = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.body);
  std::vector<long long> expect;
  const long long stride = e.disks.n + 2;
  for (int i = 0; i < e.disks.n; ++i) {
    for (int j = i + 1; j < e.disks.n; ++j)
      if (body(i) != body(j) && std::hypot(x(j, 0) - x(i, 0), x(j, 1) - x(i, 1)) - r(i) - r(j) < alert)
        expect.push_back(i * stride + j);
    // Distance to the floor [0, 0.2] x {0} and to the wall {0} x [0, 0.2].
    auto dist = [](double along, double across) {
      double c = std::min(std::max(along, 0.0), 0.2);
      return std::hypot(along - c, across);
    };
    if (dist(x(i, 0), x(i, 1)) - r(i) < alert) expect.push_back(i * stride + e.disks.n);
    if (dist(x(i, 1), x(i, 0)) - r(i) < alert) expect.push_back(i * stride + e.disks.n + 1);
  }
  auto key = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.key);
  std::vector<long long> got(key.data(), key.data() + c.n);
  for (auto k : expect) {
    if (!std::binary_search(got.begin(), got.end(), k)) ADD_FAILURE() << "missed " << k / stride << " " << k % stride;
  }
  ASSERT_EQ(c.n, int(expect.size()));
  for (int k = 0; k < c.n; ++k) EXPECT_EQ(key(k), expect[k]) << k;
}

// The neighbour list must give the full detection's contacts, bit for bit and in the same
// order, while the bodies drift, turn, jump and a gate opens and closes.
TEST(NeighbourList, SameContactsAsTheFullDetectionWhileBodiesMove) {
  Lcg rnd{11};
  std::vector<BodySpec> b = scattered_lines(rnd);
  Engine e(test::settings(0, -9.81, 0.9, 0.3));
  e.build(b, {{0, 0, 0.2, 0, 1, false}, {0, 0, 0, 0.2, 1, false}, {0.1, 0, 0.1, 0.2, 1, true}});
  // Even bodies move right, odd ones left: their streams cross everywhere.
  const double alert = 0.001, skin = 0.002;
  Detector det;
  NeighbourList list;
  Contacts full, fast;
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
  const int calls = 300;
  for (int call = 0; call < calls; ++call) {
    // Two streams that meet head on (pairs at the meeting line approach at twice the
    // speed of each disk, the worst case of the skin criterion), small turns, a jump of
    // every body now and then, a gate switched off and on.
    const double step = 0.05 * skin, jump = call % 97 == 50 ? 5 * skin : 0.0;
    for (int k = 0; k < e.bodies.n; ++k) {
      q(k, 0) += (k % 2 == 0 ? step : -step) + jump * (rnd() - 0.5);
      q(k, 1) += jump * (rnd() - 0.5);
      q(k, 2) += 0.02 * (rnd() - 0.5) * step / 0.005;
    }
    Kokkos::deep_copy(e.bodies.q, q);
    refresh_disks(e.bodies, e.disks);
    if (call % 60 == 30) e.set_segment_active(2, (call / 60) % 2 == 1);
    det.run(e.bodies, e.disks, e.segments, e.materials, alert, full);
    list.run(e.bodies, e.disks, e.segments, e.materials, alert, skin, fast);
    ASSERT_EQ(fast.n, full.n) << "call " << call;
    auto same = [&](auto a, auto b, int width, const char* what) {
      auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
      auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
      for (int k = 0; k < full.n; ++k)
        for (int w = 0; w < width; ++w)
          ASSERT_EQ(ha.data()[k * width + w], hb.data()[k * width + w]) << what << " call " << call << " contact " << k;
    };
    same(full.key, fast.key, 1, "key");
    same(full.gap, fast.gap, 1, "gap");
    same(full.mu, fast.mu, 1, "mu");
    same(full.body, fast.body, 2, "body");
    same(full.normal, fast.normal, 2, "normal");
    same(full.arm_a, fast.arm_a, 2, "arm_a");
    same(full.arm_b, fast.arm_b, 2, "arm_b");
  }
  EXPECT_GT(full.n, 300);
  // The list is reused: at most one full detection in three calls.
  EXPECT_LT(list.rebuilds, calls / 3);
  EXPECT_GT(list.rebuilds, 3);
}

// Bodies on a floor, their contacts detected (alert 2 mm) and coloured from scratch.
struct ColouredScene {
  Engine e{test::settings(0, -9.81, 0.9, 0.3)};
  Contacts c;
  Colouring col;
  explicit ColouredScene(const std::vector<BodySpec>& b) { recolour(b, false); }
  // The bodies replaced, their contacts detected and coloured (keep: incrementally, from the
  // last colouring).
  void recolour(const std::vector<BodySpec>& b, bool keep) {
    e.build(b, {{-1, 0, 1, 0, 1, false}});
    Detector det;
    det.run(e.bodies, e.disks, e.segments, e.materials, 0.002, c);
    Incidence inc;
    inc.build(e.bodies.n, c);
    col.run(e.bodies, c, inc, keep);
  }
};

// 30 x 10 disks 0.5 mm apart: a pile's worth of contacts once the alert distance counts.
std::vector<BodySpec> disk_grid() {
  std::vector<BodySpec> b;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 10; ++j) b.push_back(test::line(0.0205 * i, 0.0205 * j + 0.01, 1, 0.01));
  return b;
}

TEST(Colour, NoTwoContactsOfOneColourShareAMovableBody) {
  ColouredScene scene(disk_grid());
  Engine& e = scene.e;
  Contacts& c = scene.c;
  Colouring& col = scene.col;
  ASSERT_GT(c.n, 500);
  EXPECT_LE(col.ncolours, 12);
  auto colour = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.colour);
  auto cb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.body);
  std::vector<std::vector<int>> seen(col.ncolours, std::vector<int>(e.bodies.n, 0));
  for (int k = 0; k < c.n; ++k)
    for (int side = 0; side < 2; ++side)
      if (cb(k, side) >= 0) {
        EXPECT_EQ(seen[colour(k)][cb(k, side)]++, 0) << "contact " << k;
      }
}

// Swept by bands (nscd/band_height), the groups are colours cut by height: still no two
// contacts of a group share a movable body, the groups run from the lowest band up, and
// every contact is in exactly one group.
TEST(Colour, BandedGroupsAreColoursOrderedByHeight) {
  ColouredScene scene(disk_grid());
  Engine& e = scene.e;
  Contacts& c = scene.c;
  Colouring& col = scene.col;
  const int plain = col.groups;
  EXPECT_EQ(plain, col.ncolours);
  col.band_height = 0.03;
  Incidence inc;
  inc.build(e.bodies.n, c);
  col.run(e.bodies, c, inc, false);
  ASSERT_GT(col.groups, 3 * col.ncolours);  // 0.2 m of contacts in 0.03 m bands: 7 bands
  auto start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), col.colour_start);
  auto order = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), col.order);
  auto cb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.body);
  auto arm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.arm_b);
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
  std::vector<int> times(c.n, 0);
  double below = -1e300, band_top = -1e300;  // highest contact point of the bands before, of this one
  for (int g = 0; g < col.groups; ++g) {
    if (g % col.ncolours == 0) below = std::max(below, band_top);
    std::vector<int> seen(e.bodies.n, 0);
    double lo = 1e300, hi = -1e300;
    for (int i = start(g); i < start(g + 1); ++i) {
      const int k = order(i);
      ++times[k];
      for (int side = 0; side < 2; ++side) {
        if (cb(k, side) >= 0) { EXPECT_EQ(seen[cb(k, side)]++, 0) << "group " << g << " contact " << k; }
      }
      const double y = q(cb(k, 1), 1) + arm(k, 1);
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    if (start(g + 1) == start(g)) continue;
    EXPECT_GE(lo, below) << "group " << g << " lies below a band swept before it";
    EXPECT_LE(hi - lo, col.band_height + 1e-12) << "group " << g;
    band_top = std::max(band_top, hi);
  }
  for (int k = 0; k < c.n; ++k) EXPECT_EQ(times[k], 1) << "contact " << k;
}

// Without bands a group is a colour: its contacts, each once, listed in contact order on host
// threads (each chunk places its own; the order does not change the sweep, but no thread
// count changes it either), and the offsets count the colours' contacts.
TEST(Colour, GroupsAreTheColoursInContactOrder) {
  ColouredScene scene(disk_grid());
  Contacts& c = scene.c;
  Colouring& col = scene.col;
  ASSERT_EQ(col.groups, col.ncolours);
  ASSERT_GT(c.n, 100);
  auto start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), col.colour_start);
  auto order = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), col.order);
  auto colour = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.colour);
  std::vector<int> count(col.ncolours, 0);
  for (int k = 0; k < c.n; ++k) ++count[colour(k)];
  EXPECT_EQ(start(0), 0);
  for (int g = 0; g < col.groups; ++g) {
    EXPECT_EQ(start(g + 1) - start(g), count[g]) << "group " << g;
    for (int i = start(g); i < start(g + 1); ++i) {
      EXPECT_EQ(colour(order(i)), g) << "place " << i;
      if (kHostExec && i > start(g)) EXPECT_LT(order(i - 1), order(i)) << "place " << i;
    }
  }
}

// Jones-Plassmann with fixed priorities colours a contact once every neighbour of higher
// priority has its colour, with the smallest colour they lack: the greedy colouring in the
// order of decreasing priority, computed here on the host from the contacts and bodies alone.
// `preset` holds the colours an incremental colouring keeps (-1: to colour).
std::vector<int> greedy_colours(const Engine& e, const Contacts& c, const std::vector<int>& preset) {
  std::vector<int> ref = preset;
  auto cb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.body);
  auto key = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.key);
  auto flags = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.flags);
  auto priority = [&](int k) {  // splitmix64 of the key, as the colouring hashes it
    unsigned long long h = (unsigned long long)key(k) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
    return h ^ (h >> 31);
  };
  std::vector<int> order;
  for (int k = 0; k < c.n; ++k)
    if (ref[k] < 0) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](int a, int z) {
    return priority(a) != priority(z) ? priority(a) > priority(z) : a > z;
  });
  std::vector<std::vector<int>> at(e.bodies.n);  // contacts of each movable body
  for (int k = 0; k < c.n; ++k)
    for (int side = 0; side < 2; ++side)
      if (cb(k, side) >= 0 && !(flags(cb(k, side)) & kFixed)) at[cb(k, side)].push_back(k);
  for (int k : order) {
    std::vector<char> taken(c.n + 1, 0);
    for (int side = 0; side < 2; ++side)
      if (cb(k, side) >= 0 && !(flags(cb(k, side)) & kFixed))
        for (int j : at[cb(k, side)])
          if (j != k && ref[j] >= 0) taken[ref[j]] = 1;
    while (taken[++ref[k]]) {
    }
  }
  return ref;
}

void expect_colours(const Contacts& c, const Colouring& col, const std::vector<int>& ref) {
  auto colour = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.colour);
  EXPECT_EQ(col.ncolours, 1 + *std::max_element(ref.begin(), ref.end()));
  for (int k = 0; k < c.n; ++k) ASSERT_EQ(colour(k), ref[k]) << "contact " << k;
}

std::vector<BodySpec> random_lines(double shift_every_seventh = 0) {
  std::vector<BodySpec> b;
  unsigned long long s = 7;
  auto rnd = [&]() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 12; ++j) {
      b.push_back(test::line(0.0215 * i + 0.002 * rnd(), 0.0075 * j + 0.003, 3, 0.0035 * (1 + 0.05 * rnd()), M_PI * rnd()));
      if (b.size() % 7 == 0) b.back().x += shift_every_seventh;
    }
  return b;
}

TEST(Colour, IsTheGreedyColouringInPriorityOrder) {
  ColouredScene scene(random_lines());
  ASSERT_GT(scene.c.n, 1000);
  expect_colours(scene.c, scene.col, greedy_colours(scene.e, scene.c, std::vector<int>(scene.c.n, -1)));
}

// Incremental: the contacts of the last colouring (same key) keep their colour, the new ones
// are coloured greedily around them, in priority order.
TEST(Colour, IncrementalKeepsOldColoursAndIsGreedyForTheNew) {
  ColouredScene scene(random_lines());
  std::map<long long, int> before;
  {
    auto colour = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), scene.c.colour);
    auto key = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), scene.c.key);
    for (int k = 0; k < scene.c.n; ++k) before[(long long)key(k)] = colour(k);
  }
  // Every seventh grain moved sideways by a grain width: some contacts persist, some are new.
  scene.recolour(random_lines(0.004), true);
  const Contacts& c = scene.c;
  auto key = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.key);
  std::vector<int> preset(c.n, -1);
  int kept = 0;
  for (int k = 0; k < c.n; ++k)
    if (auto it = before.find((long long)key(k)); it != before.end()) {
      preset[k] = it->second;
      ++kept;
    }
  ASSERT_GT(kept, c.n / 2);
  ASSERT_LT(kept, c.n - 50);
  expect_colours(c, scene.col, greedy_colours(scene.e, c, preset));
}

// Refresh: from the last colouring from scratch of the same bodies, the colouring from
// scratch of the new contacts, bit for bit, recolouring only what changed.
bool refreshed(ColouredScene& scene, const std::vector<BodySpec>& b) {
  scene.e.build(b, {{-1, 0, 1, 0, 1, false}});
  Detector det;
  det.run(scene.e.bodies, scene.e.disks, scene.e.segments, scene.e.materials, 0.002, scene.c);
  Incidence inc;
  inc.build(scene.e.bodies.n, scene.c);
  return scene.col.refresh(scene.e.bodies, scene.c, inc);
}

TEST(Colour, RefreshIsTheColouringFromScratch) {
  ColouredScene scene(random_lines());
  const int before = scene.c.n;
  // Every 40th grain moved by 1 mm: contacts appear, go and persist.
  auto few = random_lines();
  for (size_t i = 0; i < few.size(); i += 40) few[i].x += 0.001;
  ASSERT_TRUE(refreshed(scene, few));
  EXPECT_NE(scene.c.n, before);
  expect_colours(scene.c, scene.col, greedy_colours(scene.e, scene.c, std::vector<int>(scene.c.n, -1)));
  // Derived from a refreshed colouring (the grains back) it is still the one from scratch.
  ASSERT_TRUE(refreshed(scene, random_lines()));
  EXPECT_EQ(scene.c.n, before);
  expect_colours(scene.c, scene.col, greedy_colours(scene.e, scene.c, std::vector<int>(scene.c.n, -1)));
  // After an incremental colouring there is none from scratch to derive from.
  scene.recolour(few, true);
  EXPECT_FALSE(refreshed(scene, random_lines()));
}

// A body with more contacts than the 64-bit colour mask: the search beyond the mask.
TEST(Colour, BeyondSixtyFourColoursIsStillGreedy) {
  std::vector<BodySpec> b{test::line(0.2, 0.1, 50, 0.004)};  // 50 disks, x from about 0.004 to 0.4
  for (int i = 0; i < 50; ++i)
    for (double side : {1.0, -1.0}) b.push_back(test::line(0.004 + 0.008 * i, 0.1 + side * 0.007, 1, 0.0025));
  ColouredScene scene(b);
  ASSERT_EQ(scene.c.n, 100);
  EXPECT_EQ(scene.col.ncolours, 100);
  expect_colours(scene.c, scene.col, greedy_colours(scene.e, scene.c, std::vector<int>(scene.c.n, -1)));
}

}  // namespace
}  // namespace talus

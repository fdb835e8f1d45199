#pragma once
// Which propagated nodes the adaptive sparse-sampling planner switches next
// (docs/algorithm.md section 5): the score of every stored (node, action), the
// scan that collects the switchable ones, and the choice of this iteration's
// switches (gap: the best scores; random: uniform, without replacement).
//
// Kept apart from the planner (adaptive_planner.hpp), which builds, evaluates
// and switches the tree: this part only reads the bounds the tree holds. It
// owns no node and computes no bound, so a change to the gap rule or to the
// scan can change which node is switched, never a value of the tree; and the
// scan, which is the whole cost of choosing, can be tuned here on its own.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sextant/base/fixed_vector.hpp"
#include "sextant/base/panic.hpp"
#include "sextant/base/pool.hpp"
#include "sextant/base/random.hpp"
#include "sextant/sparse/sparse_engine.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::sparse {

template <typename Profile>
class AdaptiveCandidates {
  static constexpr int kA = Profile::kMaxActions;

 public:
  // A switchable propagated node: action `action` of stored posterior `node`.
  struct Candidate {
    std::uint32_t node = 0;
    std::uint32_t action = 0;
    double score = 0.0;
    int depth = 0;
  };

  // After the planner stored `allocated` nodes breadth first (so that each
  // depth is one run of indices): no scores yet, since iteration 0 computes
  // them, in the blocks the tree uses; the first index of each depth; and the
  // weight (gamma / C)^depth of a node's value in the root's, with
  // `weight_per_level` = gamma / C.
  template <class NodePool>
  void reset(const NodePool& pool, std::uint32_t allocated, double weight_per_level) {
    const std::size_t blocks = (allocated + kScoreBlockNodes - 1) / kScoreBlockNodes;
    std::fill(score_.begin(), score_.begin() + static_cast<std::ptrdiff_t>(blocks * kScoreBlockNodes * kA),
              kNotCandidate);
    std::fill(block_dirty_.begin(), block_dirty_.begin() + static_cast<std::ptrdiff_t>(blocks), true);
    level_start_.fill(allocated);
    for (std::uint32_t idx = allocated; idx-- > 0;) {
      const auto& n = pool[Handle{idx}];
      level_start_[n.depth] = idx;
      scan_root_action_[idx] = n.root_action;
    }
    double reach = 1.0;
    for (int k = 0; k <= Profile::kMaxDepth; ++k) {
      reach_[static_cast<std::size_t>(k)] = reach;
      reach *= weight_per_level;
    }
  }

  // Recomputes the scores of stored node idx after its bounds or topology
  // changed: relevant_width times (gamma / C)^depth for each action whose bit
  // is set in `switchable`.
  template <class Node>
  void rescore(std::uint32_t idx, const Node& n, unsigned switchable, int num_actions) {
    double* score = &score_[static_cast<std::size_t>(idx) * kA];
    for (int a = 0; a < num_actions; ++a) {
      score[a] = ((switchable >> a) & 1u) != 0 ? reach_[n.depth] * relevant_width(n, a) : kNotCandidate;
    }
    block_dirty_[idx / kScoreBlockNodes] = true;
  }

  // Collects the switchable stored nodes at depths below
  // `last_switchable_depth` (gap: only in the subtrees of the leader and of
  // the root actions whose intervals overlap it, unless nothing is left
  // there). False if there is none.
  template <class Node>
  bool collect(const SparseParams& p, const Node& root, int leader, int num_actions, int last_switchable_depth) {
    list_.clear();
    const bool gap = p.strategy == Strategy::gap;
    const std::size_t wanted = static_cast<std::size_t>(p.switch_per_iteration);
    const bool top_k = keeps_best(p);
    bool in_play[kA] = {};
    for (int a = 0; a < num_actions; ++a) in_play[a] = (a == leader) || !(root.lb[leader] > root.ub[a]);
    for (int pass = 0; pass < 2 && list_.empty(); ++pass) {
      const bool filter = gap && pass == 0;
      // Past the last switchable level there is nothing left to look at.
      for (int k = 0; k < last_switchable_depth; ++k) {
        const std::uint32_t end = level_start_[static_cast<std::size_t>(k) + 1];
        for (std::uint32_t idx = level_start_[static_cast<std::size_t>(k)]; idx < end; ++idx) {
          // A block none of whose scores reaches the worst kept one holds
          // no candidate that ranks among the best: skip it.
          const std::uint32_t block = idx / kScoreBlockNodes;
          if (top_k && list_.size() == wanted && block_max(block) < list_[wanted - 1].score) {
            idx = (block + 1) * kScoreBlockNodes - 1;  // the loop's ++ moves to the next block
            continue;
          }
          const double* score = &score_[static_cast<std::size_t>(idx) * kA];
          for (int a = 0; a < num_actions; ++a) {
            if (score[a] < 0.0) continue;  // kNotCandidate: not switchable
            const int root_action = k == 0 ? a : scan_root_action_[idx];
            if (filter && !in_play[root_action]) continue;
            const Candidate c{idx, static_cast<std::uint32_t>(a), score[a], k};
            if (top_k) {
              keep_if_among_best(c, wanted);
            } else {
              SEXTANT_CHECK(list_.push_back(c));
            }
          }
        }
      }
      if (!gap) break;
    }
    return !list_.empty();
  }

  // Moves the nodes to switch in iteration `iteration` to the front of the
  // collected ones; returns how many.
  std::size_t choose(const SparseParams& p, int iteration) {
    const std::size_t m = list_.size();
    const std::size_t k =
        static_cast<std::size_t>(p.switch_per_iteration) < m ? static_cast<std::size_t>(p.switch_per_iteration) : m;
    if (p.strategy == Strategy::random) {
      const RandomStream s(p.seed, child_key(kSparseRootKey, static_cast<std::uint32_t>(iteration), 0),
                           Purpose::topology);
      for (std::size_t t = 0; t < k; ++t) {
        const std::size_t pick = t + s.below(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(m - t));
        const Candidate tmp = list_[t];
        list_[t] = list_[pick];
        list_[pick] = tmp;
      }
    } else if (!keeps_best(p)) {
      // The scan kept every candidate (a large switch count): sort the best k
      // to the front. Otherwise it kept only the best k, already in order.
      std::partial_sort(list_.begin(), list_.begin() + static_cast<std::ptrdiff_t>(k), list_.end(), ranks_before);
    }
    return k;
  }

  // Candidate i of the last collect(), in the order choose() left them.
  const Candidate& operator[](std::size_t i) const { return list_[i]; }

 private:
  // gap's order: highest score, then shallowest, then first stored (a total
  // order, so the choice never depends on how the candidates were sorted).
  static bool ranks_before(const Candidate& c, const Candidate& b) {
    if (c.score > b.score) return true;
    if (c.score < b.score) return false;
    if (c.depth != b.depth) return c.depth < b.depth;
    return c.node != b.node ? c.node < b.node : c.action < b.action;
  }

  // Up to this many switches per iteration, gap keeps only the best
  // candidates during the scan (insertion into a short sorted list) instead
  // of listing every switchable node and sorting: the scan is then the whole
  // cost of choosing, which matters when the tree holds 10^4 stored nodes
  // (Experiment 2) and the planner runs 1000 iterations.
  // (A profile may set kTopKLimit: 0 makes gap list and sort every candidate,
  // the reference the tests compare the scan with.)
  static constexpr std::size_t kTopKLimit = [] {
    if constexpr (requires { Profile::kTopKLimit; }) {
      return static_cast<std::size_t>(Profile::kTopKLimit);
    } else {
      return std::size_t{32};
    }
  }();
  static bool keeps_best(const SparseParams& p) {
    return p.strategy == Strategy::gap && static_cast<std::size_t>(p.switch_per_iteration) <= kTopKLimit;
  }

  // The part of action a's interval [lb(a), ub(a)] inside its node's value
  // interval [v_lb, v_ub]. Were the bounds monotone under refinement (they
  // are in exact computation; the estimates are so only in expectation),
  // switching (u, a) could lower v_ub only if a attains it and raise a max
  // node's v_lb only above the current one, so this ranks the candidates (a
  // zero score still stays a candidate: every iteration switches something).
  // At an informed (min) node every action's lb counts and this is ub - lb.
  template <class Node>
  static double relevant_width(const Node& n, int a) {
    const double top = n.ub[a] < n.v_ub ? n.ub[a] : n.v_ub;
    const double bottom = n.lb[a] > n.v_lb ? n.lb[a] : n.v_lb;
    return top > bottom ? top - bottom : 0.0;
  }

  // The highest score in a block of kScoreBlockNodes nodes, recomputed when
  // one of them changed since. +infinity when one is NaN: a NaN score still
  // ranks by depth and index (ranks_before), so its block is never skipped.
  double block_max(std::uint32_t block) {
    if (block_dirty_[block]) {
      const std::size_t first = static_cast<std::size_t>(block) * kScoreBlockNodes * kA;
      double m = kNotCandidate;
      for (std::size_t i = first; i < first + std::size_t{kScoreBlockNodes} * kA; ++i) {
        const double v = score_[i];
        if (std::isnan(v)) {
          m = std::numeric_limits<double>::infinity();
          break;
        }
        m = v > m ? v : m;
      }
      block_max_[block] = m;
      block_dirty_[block] = false;
    }
    return block_max_[block];
  }

  // Inserts c into list_ (sorted by ranks_before, at most `wanted` long) if it ranks among them.
  void keep_if_among_best(const Candidate& c, std::size_t wanted) {
    std::size_t size = list_.size();
    if (size == wanted) {
      if (!ranks_before(c, list_[size - 1])) return;
      list_.pop_back();
      --size;
    }
    SEXTANT_CHECK(list_.push_back(c));
    for (std::size_t i = size; i > 0 && ranks_before(list_[i], list_[i - 1]); --i) {
      const Candidate tmp = list_[i - 1];
      list_[i - 1] = list_[i];
      list_[i] = tmp;
    }
  }

  FixedVector<Candidate, Profile::kMaxPoolNodes* static_cast<std::size_t>(kA)> list_;
  // The scores of every stored (node, action), kept up to date wherever a
  // node's bounds change (rescore), so that the scan reads 8 bytes per (node,
  // action) in one array instead of two cache lines of every node: in
  // Experiment 2 it visits 10^4 stored nodes per iteration. Blocks of nodes
  // carry the maximum of their scores, so that once gap has its k best the
  // scan skips the blocks that cannot beat them.
  static constexpr double kNotCandidate = -1.0;  // scores are >= 0 otherwise
  static constexpr std::uint32_t kScoreBlockNodes = 16;
  static constexpr std::size_t kScoreBlocks = (Profile::kMaxPoolNodes + kScoreBlockNodes - 1) / kScoreBlockNodes;
  std::array<double, kScoreBlocks * kScoreBlockNodes* static_cast<std::size_t>(kA)> score_{};
  std::array<double, kScoreBlocks> block_max_{};
  std::array<bool, kScoreBlocks> block_dirty_{};
  std::array<std::uint8_t, Profile::kMaxPoolNodes> scan_root_action_{};
  std::array<std::uint32_t, Profile::kMaxDepth + 2> level_start_{};  // first stored index of each depth
  std::array<double, Profile::kMaxDepth + 1> reach_{};               // (gamma / C)^depth
};

}  // namespace sextant::sparse

// Boosted regression trees over training windows: the per-feature sort cache, the split search
// (ordered for Haar, categorical for LBP), tree growth, and one stage of Gentle/Discrete/Real AdaBoost.
//
// Invariants:
// * every per-feature result is computed by one thread in a fixed order, and per-node bests are
//   merged by (score, then lower feature index): results never depend on the thread count;
// * the sort cache holds, per feature, the sample indices in ascending value order (ties by index)
//   with the top bit set where the value differs from the previous one; features are interleaved
//   in groups of kCacheGroup (entry j of feature f at ((f / 8) * n + j) * 8 + f % 8), so that the
//   vector root search reads one feature per lane.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include "ahcc/engine/cpu_features.hpp"
#include "ahcc/train/train.hpp"
#include "train_eval.hpp"
#include "train_search.hpp"

namespace ahcc {

using train_detail::kCacheGroup;
using train_detail::stage_accepts;

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

inline uint32_t sortable(float v) {
    uint32_t u;
    std::memcpy(&u, &v, sizeof u);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

template <class T>
struct SortCache {
    static constexpr T kFlag = static_cast<T>(T(1) << (sizeof(T) * 8 - 1));
    static constexpr T kMask = static_cast<T>(kFlag - 1);
    std::unique_ptr<T[]> order;  // groups x n x kCacheGroup (padding lanes hold index 0)
    int n = 0;
    const T* feature(size_t f) const {  // entry j at [j * kCacheGroup]
        return order.get() + (f / kCacheGroup * static_cast<size_t>(n)) * kCacheGroup + f % kCacheGroup;
    }
};

template <class T>
void build_cache(const std::vector<TrainFeature>& features, const TrainSamples& s, int threads, SortCache<T>& c) {
    const int n = s.count();
    c.n = n;
    const size_t groups = (features.size() + kCacheGroup - 1) / kCacheGroup;
    c.order.reset(new T[groups * kCacheGroup * static_cast<size_t>(n)]);  // every entry is written below
    // a group's eight features are sorted into a local block, then stored in one sequential write
    parallel_chunks(static_cast<int>(groups), threads, [&](int gb, int ge) {
        std::vector<float> v(static_cast<size_t>(n));
        std::vector<uint32_t> key(static_cast<size_t>(n)), key2(static_cast<size_t>(n));
        std::vector<uint32_t> idx(static_cast<size_t>(n)), idx2(static_cast<size_t>(n));
        std::vector<uint32_t> hist(2048);
        std::vector<T> block(static_cast<size_t>(n) * kCacheGroup);
        for (int g = gb; g < ge; ++g) {
            for (int lane = 0; lane < kCacheGroup; ++lane) {
                const size_t f = static_cast<size_t>(g) * kCacheGroup + static_cast<size_t>(lane);
                if (f >= features.size()) {  // padding: index 0, never a candidate
                    for (int j = 0; j < n; ++j) block[static_cast<size_t>(j) * kCacheGroup + static_cast<size_t>(lane)] = 0;
                    continue;
                }
                s.values(features[f], v.data());
                for (int i = 0; i < n; ++i) {
                    key[static_cast<size_t>(i)] = sortable(v[static_cast<size_t>(i)]);
                    idx[static_cast<size_t>(i)] = static_cast<uint32_t>(i);
                }
                // LSD radix sort, 11 bits per pass: stable, so equal values keep ascending index order
                for (int shift = 0; shift < 33; shift += 11) {
                    std::fill(hist.begin(), hist.end(), 0u);
                    for (int i = 0; i < n; ++i) ++hist[(key[static_cast<size_t>(i)] >> shift) & 2047u];
                    if (hist[(key[0] >> shift) & 2047u] == static_cast<uint32_t>(n)) continue;  // one digit: order kept
                    uint32_t acc = 0;
                    for (auto& h : hist) {
                        const uint32_t t = h;
                        h = acc;
                        acc += t;
                    }
                    for (int i = 0; i < n; ++i) {
                        const uint32_t d = hist[(key[static_cast<size_t>(i)] >> shift) & 2047u]++;
                        key2[d] = key[static_cast<size_t>(i)];
                        idx2[d] = idx[static_cast<size_t>(i)];
                    }
                    key.swap(key2);
                    idx.swap(idx2);
                }
                for (int j = 0; j < n; ++j) {
                    const uint32_t i = idx[static_cast<size_t>(j)];
                    const bool differs = j > 0 && v[idx[static_cast<size_t>(j - 1)]] < v[i];
                    block[static_cast<size_t>(j) * kCacheGroup + static_cast<size_t>(lane)] =
                        static_cast<T>(static_cast<T>(i) | (differs ? SortCache<T>::kFlag : T(0)));
                }
            }
            std::copy(block.begin(), block.end(), c.order.get() + static_cast<size_t>(g) * static_cast<size_t>(n) * kCacheGroup);
        }
    });
}

struct Best {
    double score = kNegInf;
    int feature = -1;
    int prev = -1, cur = -1;  // ordered: the samples on either side of the threshold
    double wl = 0, wyl = 0;
    std::array<int32_t, 8> subset{};
};

inline bool better(const Best& a, const Best& b) {  // a beats b
    return a.score > b.score || (a.score == b.score && a.feature >= 0 && (b.feature < 0 || a.feature < b.feature));
}

struct NodeTotals {
    double w = 0, wy = 0;
};

// Per-level search over ordered (Haar) features. node_of[i] = node (0..K-1) or -1.
template <class T>
void search_ordered(const SortCache<T>& c, size_t nfeat, const std::vector<int>& node_of, const std::vector<double>& w,
                    const std::vector<double>& wy, const std::vector<NodeTotals>& tot, int threads, std::vector<Best>& best) {
    const size_t K = tot.size();
    const int n = c.n;
    const int nt = std::max(1, std::min(threads, static_cast<int>(nfeat)));
    std::vector<std::vector<Best>> part(static_cast<size_t>(nt), std::vector<Best>(K));
    parallel_chunks(nt, nt, [&](int tb, int te) {
        for (int t = tb; t < te; ++t) {
            const int fb = static_cast<int>(static_cast<int64_t>(nfeat) * t / nt);
            const int fe = static_cast<int>(static_cast<int64_t>(nfeat) * (t + 1) / nt);
            std::vector<Best>& mine = part[static_cast<size_t>(t)];
            std::vector<double> wl(K), wyl(K);
            std::vector<int> last_d(K), prev(K);
            for (int f = fb; f < fe; ++f) {
                const T* o = c.feature(static_cast<size_t>(f));
                std::fill(wl.begin(), wl.end(), 0.0);
                std::fill(wyl.begin(), wyl.end(), 0.0);
                std::fill(prev.begin(), prev.end(), -1);
                int dcount = 0;
                for (int j = 0; j < n; ++j) {
                    const T e = o[static_cast<size_t>(j) * kCacheGroup];
                    dcount += (e & SortCache<T>::kFlag) ? 1 : 0;
                    const int i = static_cast<int>(e & SortCache<T>::kMask);
                    const int k = node_of[static_cast<size_t>(i)];
                    if (k < 0) continue;
                    const size_t kk = static_cast<size_t>(k);
                    if (prev[kk] >= 0 && last_d[kk] != dcount) {
                        const double L = wl[kk], R = tot[kk].w - L;
                        if (L > 0 && R > 0) {
                            const double yl = wyl[kk], yr = tot[kk].wy - yl;
                            const double num = yl * yl * R + yr * yr * L, den = L * R;
                            Best& b = mine[kk];
                            // pre-test without the division; its margin (1e-12) is far above the rounding
                            // of b.score * den, so no candidate that wins the exact test is skipped
                            if (num >= b.score * den * (1.0 - 1e-12)) {
                                const double score = num / den;
                                if (score > b.score || (score == b.score && b.feature < 0)) {
                                    b.score = score;
                                    b.feature = f;
                                    b.prev = prev[kk];
                                    b.cur = i;
                                    b.wl = L;
                                    b.wyl = yl;
                                }
                            }
                        }
                    }
                    wl[kk] += w[static_cast<size_t>(i)];
                    wyl[kk] += wy[static_cast<size_t>(i)];
                    prev[kk] = i;
                    last_d[kk] = dcount;
                }
            }
        }
    });
    best.assign(K, Best{});
    for (const auto& p : part)
        for (size_t k = 0; k < K; ++k)
            if (better(p[k], best[k])) best[k] = p[k];
}

#if defined(AHCC_HAVE_AVX2)
// The search of a tree's root (one node) with the vector kernels: the groups of features split
// between the threads, each lane keeping the best of its features; merged as search_ordered merges.
void search_root(const SortCache<uint16_t>& c, size_t nfeat, const std::vector<int>& node_of, const std::vector<double>& w,
                 const std::vector<double>& wy, const NodeTotals& tot, int threads, std::vector<Best>& best) {
    std::vector<double> wsel(w.size());
    for (size_t i = 0; i < w.size(); ++i) wsel[i] = node_of[i] >= 0 ? w[i] : -1.0;
    std::unique_ptr<double[]> pair_buf(new double[2 * w.size() + 2]);  // +2: room to align to 16 bytes
    double* pairs = pair_buf.get() + ((reinterpret_cast<uintptr_t>(pair_buf.get()) & 15u) ? 1 : 0);
    for (size_t i = 0; i < w.size(); ++i) {
        pairs[2 * i] = wsel[i];
        pairs[2 * i + 1] = wy[i];
    }
    const train_detail::RootSearch a{c.order.get(), c.n, static_cast<int>(nfeat), wsel.data(), wy.data(), pairs, tot.w, tot.wy};
    const int groups = static_cast<int>((nfeat + kCacheGroup - 1) / kCacheGroup);
    const int nt = std::max(1, std::min(threads, groups));
#if defined(AHCC_HAVE_AVX512)
    const bool wide = simd_at_least(SimdLevel::avx512);
#endif
    std::vector<Best> part(static_cast<size_t>(nt));
    parallel_chunks(nt, nt, [&](int tb, int te) {
        for (int t = tb; t < te; ++t) {
            train_detail::RootBest lanes[kCacheGroup];
            const int gb = static_cast<int>(static_cast<int64_t>(groups) * t / nt);
            const int ge = static_cast<int>(static_cast<int64_t>(groups) * (t + 1) / nt);
#if defined(AHCC_HAVE_AVX512)
            if (wide)
                train_detail::search_root_avx512(a, gb, ge, lanes);
            else
#endif
                train_detail::search_root_avx2(a, gb, ge, lanes);
            Best& mine = part[static_cast<size_t>(t)];
            for (const auto& l : lanes) {
                Best b;
                b.score = l.score;
                b.feature = l.feature;
                b.prev = l.prev;
                b.cur = l.cur;
                b.wl = l.wl;
                b.wyl = l.wyl;
                if (better(b, mine)) mine = b;
            }
        }
    });
    best.assign(1, Best{});
    for (const auto& p : part)
        if (better(p, best[0])) best[0] = p;
}
#endif

// Per-level search over categorical (LBP) features: categories ordered by mean wy/w, best prefix.
void search_categorical(const std::vector<uint8_t>& codes, size_t nfeat, int n, const std::vector<int>& node_of,
                        const std::vector<double>& w, const std::vector<double>& wy, const std::vector<NodeTotals>& tot,
                        int threads, std::vector<Best>& best) {
    const size_t K = tot.size();
    const int nt = std::max(1, std::min(threads, static_cast<int>(nfeat)));
    std::vector<std::vector<Best>> part(static_cast<size_t>(nt), std::vector<Best>(K));
    parallel_chunks(nt, nt, [&](int tb, int te) {
        for (int t = tb; t < te; ++t) {
            const int fb = static_cast<int>(static_cast<int64_t>(nfeat) * t / nt);
            const int fe = static_cast<int>(static_cast<int64_t>(nfeat) * (t + 1) / nt);
            std::vector<double> hw(K * 256), hwy(K * 256);
            std::vector<int> cats;
            for (int f = fb; f < fe; ++f) {
                std::fill(hw.begin(), hw.end(), 0.0);
                std::fill(hwy.begin(), hwy.end(), 0.0);
                const uint8_t* cf = codes.data() + static_cast<size_t>(f) * static_cast<size_t>(n);
                for (int i = 0; i < n; ++i) {
                    const int k = node_of[static_cast<size_t>(i)];
                    if (k < 0) continue;
                    const size_t q = static_cast<size_t>(k) * 256 + cf[i];
                    hw[q] += w[static_cast<size_t>(i)];
                    hwy[q] += wy[static_cast<size_t>(i)];
                }
                for (size_t k = 0; k < K; ++k) {
                    const double* a = hw.data() + k * 256;
                    const double* b = hwy.data() + k * 256;
                    cats.clear();
                    for (int q = 0; q < 256; ++q)
                        if (a[q] > 0) cats.push_back(q);
                    if (cats.size() < 2) continue;
                    std::stable_sort(cats.begin(), cats.end(), [&](int p, int q) { return b[p] / a[p] < b[q] / a[q]; });
                    double L = 0, yl = 0;
                    for (size_t m = 0; m + 1 < cats.size(); ++m) {
                        L += a[cats[m]];
                        yl += b[cats[m]];
                        const double R = tot[k].w - L, yr = tot[k].wy - yl;
                        if (!(L > 0 && R > 0)) continue;
                        const double score = (yl * yl * R + yr * yr * L) / (L * R);
                        Best& bb = part[static_cast<size_t>(t)][k];
                        if (score > bb.score || (score == bb.score && bb.feature < 0)) {
                            bb.score = score;
                            bb.feature = f;
                            bb.wl = L;
                            bb.wyl = yl;
                            bb.subset.fill(0);
                            for (size_t u = 0; u <= m; ++u) {
                                const int c = cats[u];
                                bb.subset[static_cast<size_t>(c >> 5)] = static_cast<int32_t>(
                                    static_cast<uint32_t>(bb.subset[static_cast<size_t>(c >> 5)]) | (1u << (c & 31)));
                            }
                        }
                    }
                }
            }
        }
    });
    best.assign(K, Best{});
    for (const auto& p : part)
        for (size_t k = 0; k < K; ++k)
            if (better(p[k], best[k])) best[k] = p[k];
}

// The training set of one stage with its search structure.
struct StageData {
    const std::vector<TrainFeature>& features;
    const TrainSamples& s;
    bool lbp;
    SortCache<uint16_t> c16;
    SortCache<uint32_t> c32;
    std::vector<uint8_t> codes;
    int threads;

    StageData(const std::vector<TrainFeature>& f, const TrainSamples& smp, int th)
        : features(f), s(smp), lbp(smp.lbp()), threads(th) {
        if (lbp) {
            const size_t n = static_cast<size_t>(s.count());
            codes.assign(f.size() * n, 0);
            parallel_chunks(static_cast<int>(f.size()), threads, [&](int b, int e) {
                std::vector<float> v(n);
                for (int k = b; k < e; ++k) {
                    s.values(f[static_cast<size_t>(k)], v.data());
                    for (size_t i = 0; i < n; ++i) codes[static_cast<size_t>(k) * n + i] = static_cast<uint8_t>(v[i]);
                }
            });
        } else if (s.count() < 32768) {
            build_cache(f, s, threads, c16);
        } else {
            build_cache(f, s, threads, c32);
        }
    }

    void search(const std::vector<int>& node_of, const std::vector<double>& w, const std::vector<double>& wy,
                const std::vector<NodeTotals>& tot, std::vector<Best>& best) const {
        if (lbp)
            search_categorical(codes, features.size(), s.count(), node_of, w, wy, tot, threads, best);
#if defined(AHCC_HAVE_AVX2)
        else if (s.count() < 32768 && tot.size() == 1 && simd_at_least(SimdLevel::avx2))
            search_root(c16, features.size(), node_of, w, wy, tot[0], threads, best);
#endif
        else if (s.count() < 32768)
            search_ordered(c16, features.size(), node_of, w, wy, tot, threads, best);
        else
            search_ordered(c32, features.size(), node_of, w, wy, tot, threads, best);
    }
};

double leaf_value(BoostType b, double w, double wy) {
    if (!(w > 0)) return 0.0;
    switch (b) {
        case BoostType::gab:
            return wy / w;
        case BoostType::dab:
            return wy > 0 ? 1.0 : -1.0;
        case BoostType::rab: {
            const double eps = 1e-5;
            double p = 0.5 * (w + wy) / w;  // weighted fraction of positives
            p = std::min(std::max(p, eps), 1.0 - eps);
            return 0.5 * std::log(p / (1.0 - p));
        }
    }
    return 0.0;
}

struct BNode {
    int feature = -1;
    float threshold = 0.f;
    std::array<int32_t, 8> subset{};
    int child[2] = {-1, -1};
    double value = 0.0;
};

// Grows one tree on the active samples (active[i] != 0) level by level; false if the root cannot split.
bool grow_tree(const StageData& d, const BoostParams& p, const std::vector<float>& y, const std::vector<double>& w,
               const std::vector<uint8_t>& active, TrainTree& out) {
    const int n = d.s.count();
    std::vector<double> wy(static_cast<size_t>(n));
    for (size_t i = 0; i < wy.size(); ++i) wy[i] = w[i] * static_cast<double>(y[i]);
    std::vector<BNode> nodes(1);
    std::vector<int> level = {0};          // node ids of the current level
    std::vector<int> node_of(static_cast<size_t>(n));  // index into `level`, or -1
    for (int i = 0; i < n; ++i) node_of[static_cast<size_t>(i)] = active[static_cast<size_t>(i)] ? 0 : -1;
    std::vector<float> v(static_cast<size_t>(n));
    for (int depth = 0;; ++depth) {
        const size_t K = level.size();
        std::vector<NodeTotals> tot(K);
        std::vector<int> count(K, 0), npos(K, 0);
        for (int i = 0; i < n; ++i) {
            const int k = node_of[static_cast<size_t>(i)];
            if (k < 0) continue;
            tot[static_cast<size_t>(k)].w += w[static_cast<size_t>(i)];
            tot[static_cast<size_t>(k)].wy += wy[static_cast<size_t>(i)];
            ++count[static_cast<size_t>(k)];
            npos[static_cast<size_t>(k)] += y[static_cast<size_t>(i)] > 0 ? 1 : 0;
        }
        for (size_t k = 0; k < K; ++k) nodes[static_cast<size_t>(level[k])].value = leaf_value(p.boost, tot[k].w, tot[k].wy);
        if (depth >= p.max_depth) break;
        std::vector<uint8_t> can(K);
        bool any = false;
        for (size_t k = 0; k < K; ++k) {
            can[k] = count[k] >= p.min_node_samples && npos[k] > 0 && npos[k] < count[k];
            any = any || can[k];
        }
        if (!any) break;
        for (int i = 0; i < n; ++i) {
            const int k = node_of[static_cast<size_t>(i)];
            if (k >= 0 && !can[static_cast<size_t>(k)]) node_of[static_cast<size_t>(i)] = -1;
        }
        std::vector<Best> best;
        d.search(node_of, w, wy, tot, best);
        std::vector<int> next;
        std::vector<int> child_slot(2 * K, -1);
        for (size_t k = 0; k < K; ++k) {
            if (!can[k] || best[k].feature < 0) continue;
            const size_t id = static_cast<size_t>(level[k]);  // nodes grows below: no references into it
            nodes[id].feature = best[k].feature;
            const TrainFeature& f = d.features[static_cast<size_t>(best[k].feature)];
            if (d.lbp) {
                nodes[id].subset = best[k].subset;
            } else {
                nodes[id].threshold = (d.s.value(f, best[k].prev) + d.s.value(f, best[k].cur)) * 0.5f;
            }
            for (int side = 0; side < 2; ++side) {
                nodes[id].child[side] = static_cast<int>(nodes.size());
                child_slot[2 * k + static_cast<size_t>(side)] = static_cast<int>(next.size());
                next.push_back(static_cast<int>(nodes.size()));
                nodes.emplace_back();
            }
        }
        if (depth == 0 && next.empty()) return false;
        if (next.empty()) break;
        // route the samples of split nodes to their children
        std::vector<int> new_of(static_cast<size_t>(n), -1);
        for (size_t k = 0; k < K; ++k) {
            const BNode& nd = nodes[static_cast<size_t>(level[k])];
            if (nd.feature < 0) continue;
            d.s.values(d.features[static_cast<size_t>(nd.feature)], v.data());
            for (int i = 0; i < n; ++i) {
                if (node_of[static_cast<size_t>(i)] != static_cast<int>(k)) continue;
                const float x = v[static_cast<size_t>(i)];
                const bool left = d.lbp ? train_detail::subset_has(nd.subset, static_cast<int>(x)) : x <= nd.threshold;
                new_of[static_cast<size_t>(i)] = child_slot[2 * k + (left ? 0u : 1u)];
            }
        }
        node_of.swap(new_of);
        level.swap(next);
    }
    // breadth-first numbering as traincascade writes it: internal nodes 0.., leaves 0.. in queue order
    out = TrainTree{};
    std::vector<int> queue = {0};
    std::vector<int> id_of(nodes.size(), -1);
    id_of[0] = 0;
    int next_internal = 1;
    for (size_t q = 0; q < queue.size(); ++q) {
        const BNode& nd = nodes[static_cast<size_t>(queue[q])];
        int ch[2];
        for (int side = 0; side < 2; ++side) {
            const BNode& c = nodes[static_cast<size_t>(nd.child[side])];
            if (c.feature >= 0) {
                id_of[static_cast<size_t>(nd.child[side])] = next_internal;
                ch[side] = next_internal++;
                queue.push_back(nd.child[side]);
            } else {
                ch[side] = -static_cast<int>(out.leaves.size());
                out.leaves.push_back(static_cast<float>(c.value));
            }
        }
        out.left.push_back(ch[0]);
        out.right.push_back(ch[1]);
        out.feature.push_back(nd.feature);
        out.threshold.push_back(nd.threshold);
        if (d.lbp) out.subset.push_back(nd.subset);
    }
    return true;
}

// traincascade's trim_weights: drop the lightest samples that together hold (1 - rate) of the weight.
void trim(const std::vector<double>& w, double rate, std::vector<uint8_t>& active) {
    const size_t n = w.size();
    if (rate <= 0.0 || rate >= 1.0) {
        std::fill(active.begin(), active.end(), uint8_t(1));
        return;
    }
    std::vector<double> sorted(w);
    std::sort(sorted.begin(), sorted.end());
    double sum = 1.0 - rate;
    size_t i = 0;
    for (; i < n; ++i) {
        if (sum <= 0) break;
        sum -= sorted[i];
    }
    const double thr = i < n ? sorted[i] : std::numeric_limits<double>::max();
    for (size_t k = 0; k < n; ++k) active[k] = w[k] >= thr ? 1 : 0;
}

}  // namespace

TrainSplit train_best_split(const std::vector<TrainFeature>& features, const TrainSamples& s, const float* y,
                            const double* w, int threads) {
    StageData d(features, s, threads);
    const size_t n = static_cast<size_t>(s.count());
    std::vector<int> node_of(n);
    std::vector<double> ww(w, w + n), wy(n);
    std::vector<NodeTotals> tot(1);
    for (size_t i = 0; i < n; ++i) {
        wy[i] = w[i] * static_cast<double>(y[i]);
        node_of[i] = w[i] > 0 ? 0 : -1;
        if (node_of[i] == 0) {
            tot[0].w += w[i];
            tot[0].wy += wy[i];
        }
    }
    std::vector<Best> best;
    d.search(node_of, ww, wy, tot, best);
    TrainSplit r;
    if (best[0].feature < 0) return r;
    const TrainFeature& f = features[static_cast<size_t>(best[0].feature)];
    r.feature = best[0].feature;
    r.score = best[0].score;
    if (!s.lbp()) r.threshold = (s.value(f, best[0].prev) + s.value(f, best[0].cur)) * 0.5f;
    r.left = best[0].wyl / best[0].wl;
    r.right = (tot[0].wy - best[0].wyl) / (tot[0].w - best[0].wl);
    return r;
}

double train_stage_sum(const TrainStage& st, const std::vector<TrainFeature>& features, const TrainSamples& s, int i) {
    return train_detail::stage_sum(st, [&](int f) { return s.value(features[static_cast<size_t>(f)], i); });
}

TrainStage CascadeTrainer::train_stage(const uint8_t* pos, int npos, const uint8_t* neg, int nneg,
                                       const StageProgress& progress, double& hit_rate, double& false_alarm) {
    if (npos < 1 || nneg < 1) throw std::invalid_argument("a stage needs at least one positive and one negative");
    const size_t area = static_cast<size_t>(w_ * h_);
    const int n = npos + nneg;
    std::vector<uint8_t> pix(static_cast<size_t>(n) * area);
    std::copy(pos, pos + static_cast<size_t>(npos) * area, pix.begin());
    std::copy(neg, neg + static_cast<size_t>(nneg) * area, pix.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(npos) * area));
    bool tilted = false;
    for (const auto& f : features_) tilted = tilted || f.tilted;
    const TrainSamples s(pix.data(), n, w_, h_, lbp_, tilted);
    const StageData d(features_, s, threads_);
    std::vector<float> y(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) y[static_cast<size_t>(i)] = i < npos ? 1.f : -1.f;
    std::vector<double> w(static_cast<size_t>(n), 1.0 / n), sum(static_cast<size_t>(n), 0.0), f(static_cast<size_t>(n));
    std::vector<uint8_t> active(static_cast<size_t>(n), 1);
    TrainStage st;
    std::vector<double> ps(static_cast<size_t>(npos));
    std::vector<float> v(static_cast<size_t>(n));
    hit_rate = 1.0;
    false_alarm = 1.0;
    while (static_cast<int>(st.trees.size()) < p_.max_weak) {
        TrainTree t;
        if (!grow_tree(d, p_, y, w, active, t)) break;
        // predictions of the new tree on every sample (trimmed ones included)
        {
            TrainStage one;
            one.trees.push_back(t);
            parallel_chunks(n, threads_, [&](int b, int e) {
                for (int i = b; i < e; ++i) f[static_cast<size_t>(i)] = train_stage_sum(one, features_, s, i);
            });
        }
        if (p_.boost == BoostType::dab) {
            double err = 0, tw = 0;
            for (int i = 0; i < n; ++i) {
                tw += w[static_cast<size_t>(i)];
                if ((f[static_cast<size_t>(i)] > 0) != (y[static_cast<size_t>(i)] > 0)) err += w[static_cast<size_t>(i)];
            }
            err = std::min(std::max(err / tw, 1e-10), 1.0 - 1e-10);
            const double C = std::log((1.0 - err) / err);
            for (auto& l : t.leaves) l = static_cast<float>(static_cast<double>(l) * C);
            for (int i = 0; i < n; ++i) {
                const bool miss = (f[static_cast<size_t>(i)] > 0) != (y[static_cast<size_t>(i)] > 0);
                f[static_cast<size_t>(i)] = f[static_cast<size_t>(i)] > 0 ? static_cast<double>(static_cast<float>(C))
                                                                        : static_cast<double>(static_cast<float>(-C));
                if (miss) w[static_cast<size_t>(i)] *= std::exp(C);
            }
        } else {
            for (int i = 0; i < n; ++i)
                w[static_cast<size_t>(i)] *= std::exp(-static_cast<double>(y[static_cast<size_t>(i)]) * f[static_cast<size_t>(i)]);
        }
        double tw = 0;
        for (double x : w) tw += x;
        for (double& x : w) x /= tw;
        for (int i = 0; i < n; ++i) sum[static_cast<size_t>(i)] += f[static_cast<size_t>(i)];
        st.trees.push_back(std::move(t));
        trim(w, p_.weight_trim_rate, active);
        // stage threshold from the hit rate (traincascade's isErrDesired)
        for (int i = 0; i < npos; ++i) ps[static_cast<size_t>(i)] = sum[static_cast<size_t>(i)];
        std::sort(ps.begin(), ps.end());
        const int ti = std::min(npos - 1, static_cast<int>((1.0f - static_cast<float>(p_.min_hit_rate)) * static_cast<float>(npos)));
        st.threshold = static_cast<float>(ps[static_cast<size_t>(ti)]);
        int pos_true = npos - ti;
        for (int i = ti - 1; i >= 0; --i)
            if (std::abs(ps[static_cast<size_t>(i)] - static_cast<double>(st.threshold)) < std::numeric_limits<float>::epsilon()) ++pos_true;
        hit_rate = static_cast<double>(pos_true) / npos;
        int nfalse = 0;
        for (int i = npos; i < n; ++i) nfalse += stage_accepts(sum[static_cast<size_t>(i)], st.threshold) ? 1 : 0;
        false_alarm = static_cast<double>(nfalse) / nneg;
        if (progress) progress(static_cast<int>(st.trees.size()), hit_rate, false_alarm);
        if (false_alarm <= p_.max_false_alarm) break;
        bool any = false;
        for (auto a : active) any = any || a;
        if (!any) break;
    }
    if (st.trees.empty()) throw std::runtime_error("no weak classifier could be trained (all features constant?)");
    stages_.push_back(st);
    return st;
}

}  // namespace ahcc

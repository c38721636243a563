// The field kernel's body, compiled once per instruction set with -O3 and OpenMP by
// field_kernel_avx2.cpp and field_kernel_avx512.cpp (flags in core/CMakeLists.txt) into
// namespace PROREFF_KERNEL_NS; FieldKernel (field_kernel.cpp) picks the build at run time. The
// including file renames Eigen so each build's wide-vector instantiations and 64-byte allocator
// never meet the rest of the project's Eigen.
#ifndef PROREFF_KERNEL_NS
#error "include from field_kernel_avx2.cpp or field_kernel_avx512.cpp"
#endif
#define EIGEN_DONT_PARALLELIZE
#include "core/field/field_kernel_backend.h"

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/field/bf16_gemm.h"
#include "core/field/param_layout.h"
#include "core/field/rodrigues.h"

namespace proreff::PROREFF_KERNEL_NS {
namespace {

using Mat = Eigen::MatrixXf;
using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using WMap = Eigen::Map<const RowMat>;
using GMap = Eigen::Map<RowMat>;
using BMap = Eigen::Map<const Eigen::VectorXf>;
using GBMap = Eigen::Map<Eigen::VectorXf>;

constexpr int kW = kFieldWidth;

struct LinearSpec {
    std::size_t w = 0, b = 0;
    int out = 0, in = 0;
};

std::vector<LinearSpec> linears(const std::vector<TensorSpec>& specs) {
    std::vector<LinearSpec> out;
    for (std::size_t i = 0; i + 1 < specs.size(); i += 2) {
        out.push_back({specs[i].offset, specs[i + 1].offset, specs[i].shape[0], specs[i].shape[1]});
    }
    return out;
}

WMap weight(const float* p, const LinearSpec& l) {
    return WMap(p + l.w, l.out, l.in);
}
BMap bias(const float* p, const LinearSpec& l) {
    return BMap(p + l.b, l.out);
}
GMap gweight(float* p, const LinearSpec& l) {
    return GMap(p + l.w, l.out, l.in);
}
GBMap gbias(float* p, const LinearSpec& l) {
    return GBMap(p + l.b, l.out);
}

inline float softplus(float s) {
    return s > 20.f ? s : std::log1p(std::exp(s));
}
inline float sigmoid(float s) {
    return 1.f / (1.f + std::exp(-s));
}

/// One triplet's cosine NLL from its cosine, 1 / |m| and variance logit s, with what the backward
/// pass needs: d loss / d m = kq qn_t + km m and d loss / d s = ds (the mean over T: invT).
struct TripletLoss {
    float var, loss, kq, km, ds;
};
inline TripletLoss tripletLoss(float cosine, float invNorm, float s, double invT) {
    TripletLoss r{};
    r.var = softplus(s) + 1e-4f;
    const float e = 1.f - cosine;
    r.loss = e * e / (2.f * r.var) + 0.5f * std::log(r.var);
    const float dCos = float(-e / r.var * invT);
    const float dVar = float((-e * e / (2.f * r.var * r.var) + 0.5f / r.var) * invT);
    // d cos / d m = (qn - cos * mu) / |m|
    r.kq = dCos * invNorm;
    r.km = -dCos * cosine * invNorm * invNorm;
    r.ds = dVar * sigmoid(s);
    return r;
}

/// Triplet t's var, loss and rotation (zeros when `rotation` is null) where `out` asks for them.
inline void writeOutputs(const TripletOutputView& out, std::size_t t, const TripletLoss& l,
                         const float* rotation) {
    if (out.var) out.var[t] = l.var;
    if (out.loss) out.loss[t] = l.loss;
    if (out.rotation)
        for (int i = 0; i < 3; ++i) out.rotation[3 * t + i] = rotation ? rotation[i] : 0.f;
}

template <class M>
void relu(M&& m) {
    m = m.cwiseMax(0.f);
}

template <class D, class H>
void reluBackward(D&& d, const H& h) {
    d.array() *= (h.array() > 0.f).template cast<float>();
}

// The 256 x 256 products of the hidden layers, in bfloat16 with float32 sums (bf16_gemm.h) or
// in float32 by Eigen. w: a row-major layer weight of `in` columns; off: the first of the kW
// columns used.

/// y = W[:, off, kW] x
template <class Y, class X>
void layerForward(bool bf16, const float* w, int in, int off, const X& x, Y&& y) {
    if (bf16) {
        gemmBf16(kW, int(x.cols()), kW, {w + off, in, 1}, {x.data(), 1, x.outerStride()}, y.data(),
                 y.outerStride(), false);
    } else {
        y.noalias() = WMap(w, kW, in).middleCols(off, kW) * x;
    }
}

/// y = W[:, off, kW]^T d
template <class Y, class D>
void layerBackward(bool bf16, const float* w, int in, int off, const D& d, Y&& y) {
    if (bf16) {
        gemmBf16(kW, int(d.cols()), kW, {w + off, 1, in}, {d.data(), 1, d.outerStride()}, y.data(),
                 y.outerStride(), false);
    } else {
        y.noalias() = WMap(w, kW, in).middleCols(off, kW).transpose() * d;
    }
}

/// G[:, off, kW] += d h^T (G row-major, `in` columns: its transpose's columns are G's rows)
template <class D, class H>
void layerGradient(bool bf16, float* g, int in, int off, const D& d, const H& h) {
    if (bf16) {
        gemmBf16(kW, kW, int(d.cols()), {h.data(), 1, h.outerStride()},
                 {d.data(), d.outerStride(), 1}, g + off, in, true);
    } else {
        GMap(g, kW, in).middleCols(off, kW).noalias() += d * h.transpose();
    }
}

using AlignedFloats = std::vector<float, Eigen::aligned_allocator<float>>;

struct Work {
    std::vector<Mat> h;    // kFieldDepth activations, 256 x C
    Mat o;                 // (E+1) x C: head output, then its gradient
    Mat d, d2;             // 256 x C gradients
    Mat hg1, hg2;          // 256 x C alignment activations
    Mat r, vr, dv, dr;     // 3 x C: rotation, rotated offsets, their gradients
    Mat s1, s6, sgq, sgt;  // 256 x P per-point sums of pre-activation gradients
    // The factored head (see Impl::factored): G h + beta per triplet, the loss's coefficients,
    // and this thread's sums for the head's gradient.
    Mat gh;                         // 256 x C
    Eigen::VectorXf kq, km, ds;     // C: d loss / d m = kq qn_t + km m; d loss / d s
    Mat headA;                      // 256 x P: sum of kq h over the triplets aiming at p
    Mat headS;                      // 256 x 256: sum of km h h^T
    Eigen::VectorXf headR, headKq;  // 256: sum of km h; P: sum of kq per target point
    Eigen::VectorXf headWs;         // 256: sum of ds h
    double headKm = 0, headDs = 0;  // sums of km and ds
    AlignedFloats gf, ga;           // gradient buffers of threads other than 0
    double loss = 0;

    /// Sizes the chunk buffers for c columns (grows only).
    void reserve(int c, int dim) {
        if (o.cols() >= c && o.rows() == dim + 1) return;
        h.assign(kFieldDepth, Mat(kW, c));
        o.resize(dim + 1, c);
        for (Mat* m : {&d, &d2, &hg1, &hg2, &gh}) m->resize(kW, c);
        for (Eigen::VectorXf* v : {&kq, &km, &ds}) v->resize(c);
        for (Mat* m : {&r, &vr, &dv, &dr}) m->resize(3, c);
    }
};

struct Impl final : FieldKernelBackend {
    int dim = 0, threads = 1, chunk = 1024;
    std::vector<LinearSpec> fl, al;
    std::size_t fieldSize = 0, alignSize = 0;
    Mat a1, a6, g1q, g1t, qn;  // per-point precomputations
    // The head without its E-wide products (issue 24): with m = Wm h + bm (Wm the head's first
    // E rows), |m|^2 = h.(G h + beta) + beta.h + |bm|^2 and m.qn_t = h.u_t + bm.qn_t, where
    // G = Wm^T Wm, beta = Wm^T bm, u_p = Wm^T qn_p; the backward pass needs only G h + beta and
    // u_t, and the head's gradient Qn A^T + Wm S + bm r^T is formed once per batch from per-point
    // and 256 x 256 sums. The same function in exact arithmetic, ~1/3 of the head's work.
    // Off when mu itself is asked for (TripletOutputView::mu) or by setFactoredHead(false).
    bool factoredHead = true;
    bool bf16 = false;                 ///< the hidden layers' products in bfloat16 (setPrecision)
    Mat headG, headU;                  // 256 x 256; 256 x P
    Eigen::VectorXf headBeta, headCq;  // 256; P: bm . qn_p
    double headBm2 = 0;
    std::vector<Work> work;
    // Staged copies of the caller's buffers (see run).
    AlignedFloats fieldCopy, alignCopy, pointsCopy, offsetsCopy, fieldGrad, alignGrad;

    double run(const float* field, const float* align, const TripletBatchView& batch,
               float* fieldGrad, float* alignGrad, const TripletOutputView* out) override;
    int threadCount() const override { return threads; }
    void setFactoredHead(bool on) override { factoredHead = on; }
    void setBf16(bool on) override { bf16 = on; }
    bool usesBf16() const override { return bf16; }
    /// run() on the staged, aligned copies.
    double runStaged(const float* field, const float* align, const TripletBatchView& batch,
                     float* fieldGrad, float* alignGrad, const TripletOutputView* out);
    void precompute(const float* f, const float* a, const TripletBatchView& b, bool factored);
    void forwardChunk(Work& w, const float* f, const float* a, const TripletBatchView& b, int begin,
                      int c, double invT, bool grad, bool factored, const TripletOutputView* out);
    void backwardChunk(Work& w, const float* f, const float* a, float* gf, float* ga,
                       const TripletBatchView& b, int begin, int c, bool factored);
    void forwardFactoredHead(Work& w, const float* f, const TripletBatchView& b, int begin, int c,
                             double invT, bool grad, bool aligned, const TripletOutputView* out);
    /// dh of the head into `d` and this thread's sums for the head's gradient.
    void backwardFactoredHead(Work& w, const float* f, const TripletBatchView& b, int begin, int c,
                              Mat& d, Mat& scratch);
};

}  // namespace

std::unique_ptr<FieldKernelBackend> makeFieldKernel(int embeddingDim, int threads, int chunk) {
    auto k = std::make_unique<Impl>();
    k->dim = embeddingDim;
    k->threads = threads > 0 ? threads : omp_get_max_threads();
    k->chunk = std::max(16, chunk);
    const auto fs = fieldTensorSpecs(embeddingDim);
    const auto as = alignTensorSpecs(embeddingDim);
    k->fl = linears(fs);
    k->al = linears(as);
    k->fieldSize = totalSize(fs);
    k->alignSize = totalSize(as);
    k->work.resize(k->threads);
    return k;
}

void Impl::precompute(const float* f, const float* a, const TripletBatchView& b, bool factored) {
    const int E = dim, P = b.numPoints;
    Eigen::Map<const Mat> q(b.points, E, P);
    a1.resize(kW, P);
    a6.resize(kW, P);
    a1.noalias() = weight(f, fl[0]).leftCols(E) * q;
    a1.colwise() += bias(f, fl[0]);
    a6.noalias() = weight(f, fl[kFieldSkipLayer]).leftCols(E) * q;
    a6.colwise() += bias(f, fl[kFieldSkipLayer]);
    if (a) {
        const auto w0 = weight(a, al[0]);
        g1q.resize(kW, P);
        g1t.resize(kW, P);
        g1q.noalias() = w0.leftCols(E) * q;
        g1q.colwise() += bias(a, al[0]);
        g1t.noalias() = w0.rightCols(E) * q;
    }
    qn = q;
    for (int p = 0; p < P; ++p) {
        const float n = qn.col(p).norm();
        if (n > 0) qn.col(p) /= n;
    }
    if (factored) {
        const auto& head = fl[kFieldDepth];
        const auto wm = weight(f, head).topRows(E);
        const auto bm = bias(f, head).head(E);
        headG.resize(kW, kW);
        headG.noalias() = wm.transpose() * wm;
        headBeta.noalias() = wm.transpose() * bm;
        headU.resize(kW, P);
        headU.noalias() = wm.transpose() * qn;
        headCq.noalias() = qn.transpose() * bm;
        headBm2 = double(bm.squaredNorm());
    }
}

void Impl::forwardChunk(Work& w, const float* f, const float* a, const TripletBatchView& b,
                        int begin, int c, double invT, bool grad, bool factored,
                        const TripletOutputView* out) {
    const int E = dim;
    const int* qi = b.qIndex + begin;
    const int* ti = b.tIndex + begin;
    Eigen::Map<const Mat> v(b.offsets + 3 * std::size_t(begin), 3, c);
    auto vr = w.vr.leftCols(c);
    if (a) {
        auto hg1 = w.hg1.leftCols(c);
        auto hg2 = w.hg2.leftCols(c);
        const auto w0 = weight(a, al[0]);
        hg1.noalias() = w0.middleCols(E, 3) * v;
        for (int k = 0; k < c; ++k) hg1.col(k) += g1q.col(qi[k]) + g1t.col(ti[k]);
        relu(hg1);
        hg2.noalias() = weight(a, al[1]) * hg1;
        hg2.colwise() += bias(a, al[1]);
        relu(hg2);
        auto r = w.r.leftCols(c);
        r.noalias() = weight(a, al[2]) * hg2;
        r.colwise() += bias(a, al[2]);
        for (int k = 0; k < c; ++k) rodriguesRotate(&r(0, k), v.data() + 3 * k, &vr(0, k));
    } else {
        vr = v;
    }
    auto& h = w.h;
    {
        auto h0 = h[0].leftCols(c);
        h0.noalias() = weight(f, fl[0]).rightCols(3) * vr;
        for (int k = 0; k < c; ++k) h0.col(k) += a1.col(qi[k]);
        relu(h0);
    }
    for (int l = 1; l < kFieldDepth; ++l) {
        auto hl = h[l].leftCols(c);
        const auto wl = weight(f, fl[l]);
        const int in = fl[l].in;
        if (l == kFieldSkipLayer) {
            layerForward(bf16, wl.data(), in, E + 3, h[l - 1].leftCols(c), hl);
            hl.noalias() += wl.middleCols(E, 3) * vr;
            for (int k = 0; k < c; ++k) hl.col(k) += a6.col(qi[k]);
        } else {
            layerForward(bf16, wl.data(), in, 0, h[l - 1].leftCols(c), hl);
            hl.colwise() += bias(f, fl[l]);
        }
        relu(hl);
    }
    const auto& head = fl[kFieldDepth];
    if (factored) {
        forwardFactoredHead(w, f, b, begin, c, invT, grad, a != nullptr, out);
        return;
    }
    auto o = w.o.leftCols(c);
    o.noalias() = weight(f, head) * h[kFieldDepth - 1].leftCols(c);
    o.colwise() += bias(f, head);
    double lossSum = 0;
    for (int k = 0; k < c; ++k) {
        auto m = o.col(k).head(E);
        const float norm = std::max(m.norm(), 1e-12f);
        const float invNorm = 1.f / norm;
        const float cosine = qn.col(ti[k]).dot(m) * invNorm;
        const float s = o(E, k);
        const TripletLoss l = tripletLoss(cosine, invNorm, s, invT);
        lossSum += l.loss;
        if (out) {
            const std::size_t t = std::size_t(begin) + k;
            if (out->mu) Eigen::Map<Eigen::VectorXf>(out->mu + t * E, E) = m * invNorm;
            writeOutputs(*out, t, l, a ? &w.r(0, k) : nullptr);
        }
        if (grad) {
            m = l.kq * qn.col(ti[k]) + l.km * m;
            o(E, k) = l.ds;
        }
    }
    w.loss += lossSum;
}

void Impl::forwardFactoredHead(Work& w, const float* f, const TripletBatchView& b, int begin, int c,
                               double invT, bool grad, bool aligned, const TripletOutputView* out) {
    const int E = dim;
    const int* ti = b.tIndex + begin;
    const auto& head = fl[kFieldDepth];
    const auto hl = w.h[kFieldDepth - 1].leftCols(c);
    auto gh = w.gh.leftCols(c);
    gh.noalias() = headG * hl;
    gh.colwise() += headBeta;
    const auto ws = weight(f, head).row(E);
    const float bs = bias(f, head)(E);
    double lossSum = 0;
    for (int k = 0; k < c; ++k) {
        const auto hk = hl.col(k);
        const double n2 = double(hk.dot(gh.col(k))) + double(headBeta.dot(hk)) + headBm2;
        const float norm = std::max(float(std::sqrt(std::max(n2, 0.0))), 1e-12f);
        const float invNorm = 1.f / norm;
        const float cosine = (hk.dot(headU.col(ti[k])) + headCq(ti[k])) * invNorm;
        const TripletLoss l = tripletLoss(cosine, invNorm, ws.dot(hk) + bs, invT);
        lossSum += l.loss;
        if (out) writeOutputs(*out, std::size_t(begin) + k, l, aligned ? &w.r(0, k) : nullptr);
        if (grad) {
            w.kq(k) = l.kq;
            w.km(k) = l.km;
            w.ds(k) = l.ds;
        }
    }
    w.loss += lossSum;
}

void Impl::backwardFactoredHead(Work& w, const float* f, const TripletBatchView& b, int begin,
                                int c, Mat& d, Mat& scratch) {
    const int E = dim;
    const int* ti = b.tIndex + begin;
    const auto hl = w.h[kFieldDepth - 1].leftCols(c);
    const auto gh = w.gh.leftCols(c);
    const auto ws = weight(f, fl[kFieldDepth]).row(E).transpose();
    const auto kq = w.kq.head(c), km = w.km.head(c), ds = w.ds.head(c);
    auto dh = d.leftCols(c);
    // d loss / d h = Wm^T (kq qn_t + km m) + ds ws = kq u_t + km (G h + beta) + ds ws
    for (int k = 0; k < c; ++k)
        dh.col(k) = kq(k) * headU.col(ti[k]) + km(k) * gh.col(k) + ds(k) * ws;
    auto hkm = scratch.leftCols(c);
    hkm.noalias() = hl * km.asDiagonal();
    w.headS.noalias() += hkm * hl.transpose();
    w.headR += hkm.rowwise().sum();
    for (int k = 0; k < c; ++k) {
        w.headA.col(ti[k]) += kq(k) * hl.col(k);
        w.headKq(ti[k]) += kq(k);
    }
    w.headWs.noalias() += hl * ds;
    w.headKm += double(km.sum());
    w.headDs += double(ds.sum());
}

void Impl::backwardChunk(Work& w, const float* f, const float* a, float* gf, float* ga,
                         const TripletBatchView& b, int begin, int c, bool factored) {
    const int E = dim;
    const int* qi = b.qIndex + begin;
    const int* ti = b.tIndex + begin;
    auto& h = w.h;
    const auto& head = fl[kFieldDepth];
    Mat* d = &w.d;
    Mat* d2 = &w.d2;
    if (factored) {
        backwardFactoredHead(w, f, b, begin, c, *d, *d2);
    } else {
        auto o = w.o.leftCols(c);
        gweight(gf, head).noalias() += o * h[kFieldDepth - 1].leftCols(c).transpose();
        gbias(gf, head) += o.rowwise().sum();
        d->leftCols(c).noalias() = weight(f, head).transpose() * o;
    }
    auto vr = w.vr.leftCols(c);
    auto dv = w.dv.leftCols(c);
    for (int l = kFieldDepth - 1; l >= 1; --l) {
        auto dl = d->leftCols(c);
        reluBackward(dl, h[l].leftCols(c));
        const auto wl = weight(f, fl[l]);
        auto gw = gweight(gf, fl[l]);
        auto next = d2->leftCols(c);
        const int in = fl[l].in;
        if (l == kFieldSkipLayer) {
            layerGradient(bf16, gw.data(), in, E + 3, dl, h[l - 1].leftCols(c));
            gw.middleCols(E, 3).noalias() += dl * vr.transpose();
            for (int k = 0; k < c; ++k) w.s6.col(qi[k]) += dl.col(k);
            dv.noalias() = wl.middleCols(E, 3).transpose() * dl;
            layerBackward(bf16, wl.data(), in, E + 3, dl, next);
        } else {
            layerGradient(bf16, gw.data(), in, 0, dl, h[l - 1].leftCols(c));
            gbias(gf, fl[l]) += dl.rowwise().sum();
            layerBackward(bf16, wl.data(), in, 0, dl, next);
        }
        std::swap(d, d2);
    }
    auto d0 = d->leftCols(c);
    reluBackward(d0, h[0].leftCols(c));
    gweight(gf, fl[0]).rightCols(3).noalias() += d0 * vr.transpose();
    for (int k = 0; k < c; ++k) w.s1.col(qi[k]) += d0.col(k);
    if (!a) return;
    // d0 lives in w.d or w.d2; the alignment backward below reuses both after this line.
    dv.noalias() += weight(f, fl[0]).rightCols(3).transpose() * d0;
    Eigen::Map<const Mat> v(b.offsets + 3 * std::size_t(begin), 3, c);
    auto dr = w.dr.leftCols(c);
    for (int k = 0; k < c; ++k)
        rodriguesRotateBackward(&w.r(0, k), v.data() + 3 * k, &dv(0, k), &dr(0, k));
    auto hg1 = w.hg1.leftCols(c);
    auto hg2 = w.hg2.leftCols(c);
    gweight(ga, al[2]).noalias() += dr * hg2.transpose();
    gbias(ga, al[2]) += dr.rowwise().sum();
    auto dg = w.d.leftCols(c);
    auto dg2 = w.d2.leftCols(c);
    dg.noalias() = weight(a, al[2]).transpose() * dr;
    reluBackward(dg, hg2);
    gweight(ga, al[1]).noalias() += dg * hg1.transpose();
    gbias(ga, al[1]) += dg.rowwise().sum();
    dg2.noalias() = weight(a, al[1]).transpose() * dg;
    reluBackward(dg2, hg1);
    gweight(ga, al[0]).middleCols(E, 3).noalias() += dg2 * v.transpose();
    for (int k = 0; k < c; ++k) {
        w.sgq.col(qi[k]) += dg2.col(k);
        w.sgt.col(ti[k]) += dg2.col(k);
    }
}

namespace {

const float* stage(AlignedFloats& copy, const float* src, std::size_t n) {
    copy.assign(src, src + n);
    return copy.data();
}

}  // namespace

double Impl::run(const float* field, const float* align, const TripletBatchView& batch,
                 float* fieldGrad, float* alignGrad, const TripletOutputView* out) {
    // Eigen's vectorised loops peel by the alignment of their operands, which changes the float
    // rounding; so that results do not depend on where the caller's buffers happen to lie (a
    // resumed run must equal an uninterrupted one), every float input and gradient is staged in
    // 64-byte aligned copies. Costs a copy of the parameters per call (~1 ms).
    Impl& m = *this;
    TripletBatchView staged = batch;
    staged.points =
        stage(m.pointsCopy, batch.points, std::size_t(batch.dim) * std::size_t(batch.numPoints));
    staged.offsets = stage(m.offsetsCopy, batch.offsets, 3 * std::size_t(batch.numTriplets));
    const float* f = stage(m.fieldCopy, field, m.fieldSize);
    const float* a = align ? stage(m.alignCopy, align, m.alignSize) : nullptr;
    if (fieldGrad) m.fieldGrad.resize(m.fieldSize);
    if (fieldGrad && align) m.alignGrad.resize(m.alignSize);
    const double loss = m.runStaged(f, a, staged, fieldGrad ? m.fieldGrad.data() : nullptr,
                                    fieldGrad && align ? m.alignGrad.data() : nullptr, out);
    if (fieldGrad) std::copy(m.fieldGrad.begin(), m.fieldGrad.end(), fieldGrad);
    if (fieldGrad && align) std::copy(m.alignGrad.begin(), m.alignGrad.end(), alignGrad);
    return loss;
}

double Impl::runStaged(const float* field, const float* align, const TripletBatchView& batch,
                       float* fieldGrad, float* alignGrad, const TripletOutputView* out) {
    Impl& m = *this;
    const bool grad = fieldGrad != nullptr;
    const int T = batch.numTriplets, P = batch.numPoints, E = m.dim;
    if (grad) {
        std::fill(fieldGrad, fieldGrad + m.fieldSize, 0.f);
        if (align) std::fill(alignGrad, alignGrad + m.alignSize, 0.f);
    }
    if (T == 0) return 0.0;
    const bool factored = m.factoredHead && !(out && out->mu);
    m.precompute(field, align, batch, factored);
    const int nt = std::min(m.threads, std::max(1, T / 64));
    const double invT = 1.0 / T;
    const int width = std::min(m.chunk, (T + nt - 1) / nt);
    for (int t = 0; t < nt; ++t) m.work[t].reserve(width, E);
#pragma omp parallel num_threads(nt)
    {
        const int t = omp_get_thread_num();
        Work& w = m.work[t];
        w.loss = 0;
        float* gf = fieldGrad;
        float* ga = alignGrad;
        if (grad) {
            if (t > 0) {
                w.gf.assign(m.fieldSize, 0.f);
                gf = w.gf.data();
                if (align) {
                    w.ga.assign(m.alignSize, 0.f);
                    ga = w.ga.data();
                }
            }
            for (Mat* s : {&w.s1, &w.s6, &w.sgq, &w.sgt}) s->setZero(kW, P);
            if (factored) {
                w.headA.setZero(kW, P);
                w.headS.setZero(kW, kW);
                w.headR.setZero(kW);
                w.headKq.setZero(P);
                w.headWs.setZero(kW);
                w.headKm = w.headDs = 0;
            }
        }
        const int begin = int(std::int64_t(T) * t / nt);
        const int end = int(std::int64_t(T) * (t + 1) / nt);
        for (int b = begin; b < end; b += m.chunk) {
            const int c = std::min(m.chunk, end - b);
            m.forwardChunk(w, field, align, batch, b, c, invT, grad, factored, out);
            if (grad) m.backwardChunk(w, field, align, gf, ga, batch, b, c, factored);
        }
    }
    double loss = 0;
    for (int t = 0; t < nt; ++t) loss += m.work[t].loss;
    if (!grad) return loss * invT;
    for (int t = 1; t < nt; ++t) {
        Work& w = m.work[t];
        Work& w0 = m.work[0];
        w0.s1 += w.s1;
        w0.s6 += w.s6;
        if (align) {
            w0.sgq += w.sgq;
            w0.sgt += w.sgt;
        }
        if (factored) {
            w0.headA += w.headA;
            w0.headS += w.headS;
            w0.headR += w.headR;
            w0.headKq += w.headKq;
            w0.headWs += w.headWs;
            w0.headKm += w.headKm;
            w0.headDs += w.headDs;
        }
    }
#pragma omp parallel for num_threads(nt) schedule(static)
    for (std::int64_t i = 0; i < std::int64_t(m.fieldSize); ++i) {
        for (int t = 1; t < nt; ++t) fieldGrad[i] += m.work[t].gf[i];
    }
    if (align) {
#pragma omp parallel for num_threads(nt) schedule(static)
        for (std::int64_t i = 0; i < std::int64_t(m.alignSize); ++i) {
            for (int t = 1; t < nt; ++t) alignGrad[i] += m.work[t].ga[i];
        }
    }
    Eigen::Map<const Mat> q(batch.points, E, P);
    const Work& w0 = m.work[0];
    if (factored) {
        // d loss / d Wm = sum (kq qn_t + km m) h^T = Qn A^T + Wm S + bm r^T; likewise for bm.
        const auto& head = m.fl[kFieldDepth];
        const auto wm = weight(field, head).topRows(E);
        const auto bm = bias(field, head).head(E);
        auto gw = gweight(fieldGrad, head);
        auto gb = gbias(fieldGrad, head);
        gw.topRows(E).noalias() += m.qn * w0.headA.transpose();
        gw.topRows(E).noalias() += wm * w0.headS;
        gw.topRows(E).noalias() += bm * w0.headR.transpose();
        gb.head(E).noalias() += m.qn * w0.headKq;
        gb.head(E).noalias() += wm * w0.headR;
        gb.head(E) += float(w0.headKm) * bm;
        gw.row(E) += w0.headWs.transpose();
        gb(E) += float(w0.headDs);
    }
    gweight(fieldGrad, m.fl[0]).leftCols(E).noalias() += w0.s1 * q.transpose();
    gbias(fieldGrad, m.fl[0]) += w0.s1.rowwise().sum();
    const auto& skip = m.fl[kFieldSkipLayer];
    gweight(fieldGrad, skip).leftCols(E).noalias() += w0.s6 * q.transpose();
    gbias(fieldGrad, skip) += w0.s6.rowwise().sum();
    if (align) {
        gweight(alignGrad, m.al[0]).leftCols(E).noalias() += w0.sgq * q.transpose();
        gweight(alignGrad, m.al[0]).rightCols(E).noalias() += w0.sgt * q.transpose();
        gbias(alignGrad, m.al[0]) += w0.sgq.rowwise().sum();
    }
    return loss * invT;
}

void fieldPredict(int embeddingDim, const float* f, const float* q, int n, const float* offsets,
                  float* mu, float* var) {
    const int E = embeddingDim;
    const auto fl = linears(fieldTensorSpecs(E));
    Eigen::Map<const Eigen::VectorXf> qv(q, E);
    const Eigen::VectorXf a1 = weight(f, fl[0]).leftCols(E) * qv + bias(f, fl[0]);
    const auto& skip = fl[kFieldSkipLayer];
    const Eigen::VectorXf a6 = weight(f, skip).leftCols(E) * qv + bias(f, skip);
    constexpr int kBlock = 64;  // weights stream from L3; small blocks keep activations in L1/L2
    const int blocks = (n + kBlock - 1) / kBlock;
    const int nt = std::max(1, std::min(omp_get_max_threads(), blocks));
#pragma omp parallel num_threads(nt)
    {
        Mat h0(kW, kBlock), h1(kW, kBlock), o(E + 1, kBlock);
#pragma omp for schedule(static)
        for (int blk = 0; blk < blocks; ++blk) {
            const int begin = blk * kBlock, c = std::min(kBlock, n - begin);
            Eigen::Map<const Mat> v(offsets + 3 * std::size_t(begin), 3, c);
            Mat* px = &h0;
            Mat* py = &h1;
            auto x0 = px->leftCols(c);
            x0.noalias() = weight(f, fl[0]).rightCols(3) * v;
            x0.colwise() += a1;
            relu(x0);
            for (int l = 1; l < kFieldDepth; ++l) {
                const auto wl = weight(f, fl[l]);
                auto x = px->leftCols(c);
                auto y = py->leftCols(c);
                if (l == kFieldSkipLayer) {
                    y.noalias() = wl.rightCols(kW) * x;
                    y.noalias() += wl.middleCols(E, 3) * v;
                    y.colwise() += a6;
                } else {
                    y.noalias() = wl * x;
                    y.colwise() += bias(f, fl[l]);
                }
                relu(y);
                std::swap(px, py);
            }
            auto oc = o.leftCols(c);
            oc.noalias() = weight(f, fl[kFieldDepth]) * px->leftCols(c);
            oc.colwise() += bias(f, fl[kFieldDepth]);
            for (int k = 0; k < c; ++k) {
                const std::size_t t = std::size_t(begin) + k;
                const auto m = oc.col(k).head(E);
                Eigen::Map<Eigen::VectorXf>(mu + t * E, E) = m / std::max(m.norm(), 1e-12f);
                var[t] = softplus(oc(E, k)) + 1e-4f;
            }
        }
    }
}

void adamUpdate(float* p, const float* g, float* m, float* v, std::size_t n, float lr, float beta1,
                float beta2, float eps, long step) {
    const float c1 = 1.f - std::pow(beta1, float(step));
    const float c2 = 1.f - std::pow(beta2, float(step));
    const float stepSize = lr / c1;
    const float invSqrtC2 = 1.f / std::sqrt(c2);
#pragma omp parallel for simd schedule(static)
    for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
        m[i] = beta1 * m[i] + (1.f - beta1) * g[i];
        v[i] = beta2 * v[i] + (1.f - beta2) * g[i] * g[i];
        p[i] -= stepSize * m[i] / (std::sqrt(v[i]) * invSqrtC2 + eps);
    }
}

float varianceFromLogit(float s) {
    return softplus(s) + 1e-4f;
}

}  // namespace proreff::PROREFF_KERNEL_NS

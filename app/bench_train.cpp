// proreff bench train: fwd + loss + bwd + Adam of the field (and alignment) on random triplets.
#include <fmt/core.h>
#include <malloc.h>

#include <sys/resource.h>

#include <chrono>
#include <random>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/field/field_trainer.h"
#include "core/util/cpu_features.h"

namespace proreff::app {
namespace {

/// Process CPU time (user + system) in seconds: with other jobs on the machine, triplets per
/// CPU-second x threads estimates the unloaded speed.
struct Options {
    int batch = 4096;
    int align = 1;
    int steps = 20;
    int points = 64;
    int dim = 768;
    int threads = 0;
    int chunk = 1024;
    int factoredHead = 1;
    std::string precision = "auto";
};

void run(const Options& o) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 256 << 20);
    std::mt19937 rng(7);
    const int perView = o.points * o.points;
    TripletBatch batch =
        randomTripletBatch(o.dim, (o.batch + perView - 1) / perView, o.points, rng);
    batch.qIndex.resize(o.batch);
    batch.tIndex.resize(o.batch);
    batch.offsets.conservativeResize(3, o.batch);
    FieldModel field(o.dim, 1);
    AlignModel align(o.dim, 2);
    TrainerOptions topt;
    topt.threads = o.threads;
    topt.chunk = o.chunk;
    topt.factoredHead = o.factoredHead != 0;
    topt.precision = o.precision;
    FieldTrainer trainer(field, o.align ? &align : nullptr, topt);
    trainer.step(batch);  // warm-up: first-touch of the work buffers
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    float loss = 0;
    for (int s = 0; s < o.steps; ++s) loss = trainer.step(batch);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpuSeconds() - c0;
    fmt::print(
        "{{\"bench\":\"train\",\"triplets_per_s\":{:.0f},\"ms_per_step\":{:.2f},\"batch\":{},"
        "\"align\":{},\"threads\":{},\"points\":{},\"dim\":{},\"cpu_ms_per_step\":{:.2f},"
        "\"loss\":{:.4f},\"head\":\"{}\",\"kernel\":\"{}\",\"isa\":\"{}\"}}\n",
        double(o.batch) * o.steps / sec, 1000.0 * sec / o.steps, o.batch, o.align,
        trainer.threads(), o.points, o.dim, 1000.0 * cpu / o.steps, loss,
        o.factoredHead ? "factored" : "full", trainer.precision(), kernelIsaName(kernelIsa()));
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand("train", "Field training speed (triplets per second)");
    auto o = std::make_shared<Options>();
    addInt(*cmd, "--batch", o->batch, 1, 10000000, "Triplets per step");
    addInt(*cmd, "--align", o->align, 0, 1, "1: with the alignment network, 0: without");
    addInt(*cmd, "--steps", o->steps, 1, 1000000, "Timed steps");
    addInt(*cmd, "--points", o->points, 1, 100000, "Points per viewpoint (points^2 triplets each)");
    addInt(*cmd, "--dim", o->dim, 1, 8192, "Embedding size E");
    addInt(*cmd, "--threads", o->threads, 0, kMaxThreads, "Threads (0: OpenMP default)");
    addInt(*cmd, "--chunk", o->chunk, 1, 10000000, "Triplets per GEMM block");
    addInt(*cmd, "--factored-head", o->factoredHead, 0, 1,
           "1: the head through 256 x 256 products, 0: the full E-wide head")
        ->capture_default_str();
    addChoice(*cmd, "--precision", o->precision, {"auto", "fp32", "bf16"},
              "The hidden layers' products: bf16 where the CPU has AVX512-BF16 (auto), or fp32")
        ->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(train, setup);
}  // namespace proreff::app

// proreff bench encode: stand-in encoder speed on a synthetic 320 x 256 instance image.
#include <fmt/core.h>
#include <chrono>
#include <ctime>
#include <memory>
#include <opencv2/core.hpp>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/features/encoder_factory.h"
#include "core/features/synth_random.h"

namespace proreff::app {
namespace {

struct Options {
    std::string encoder = "synth-dino";
    int images = 90;
    int width = 320, height = 256;
};

void run(const Options& o) {
    const std::unique_ptr<Encoder> enc = createEncoder(o.encoder);
    static const char* kCategories[] = {"wall",    "floor", "kettle", "pot",   "cup",  "counter",
                                        "cabinet", "chair", "table",  "plant", "lamp", "towel"};
    std::vector<InstanceInfo> infos = {{}};
    for (uint32_t i = 1; i <= 40; ++i) infos.push_back({kCategories[i % 12], i % 3 ? "k" : "l", i});
    cv::Mat instance(o.height, o.width, CV_16UC1, cv::Scalar(1));
    uint64_t state = 7;
    for (uint16_t id = 2; id <= 40; ++id) {
        const int x = int(synth::splitmix64(state) % uint64_t(o.width - 4));
        const int y = int(synth::splitmix64(state) % uint64_t(o.height - 4));
        const int w = 4 + int(synth::splitmix64(state) % 80),
                  h = 4 + int(synth::splitmix64(state) % 60);
        instance(cv::Rect(x, y, std::min(w, o.width - x), std::min(h, o.height - y))).setTo(id);
    }
    EncoderInput in;
    in.instance = instance;
    in.instances = &infos;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    double checksum = 0;
    for (int i = 0; i < o.images; ++i) {
        in.viewSeed = uint64_t(i);
        checksum += enc->encode(in).data[0];
    }
    const double cpu = cpuSeconds() - c0;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fmt::print(
        "{{\"bench\":\"encode\",\"encoder\":\"{}\",\"image\":\"{}x{}\",\"grid\":\"{}x{}\","
        "\"dim\":{},\"images\":{},\"ms_per_image_wall\":{:.3f},\"ms_per_image_cpu\":{:.3f},"
        "\"checksum\":{:.6f}}}\n",
        enc->name(), o.width, o.height, enc->gridCols(), enc->gridRows(), enc->dim(), o.images,
        1e3 * wall / o.images, 1e3 * cpu / o.images, checksum);
}

void setup(CLI::App& bench) {
    auto opts = std::make_shared<Options>();
    auto* cmd = bench.add_subcommand("encode", "Stand-in encoder speed (ms per 320x256 image)");
    addChoice(*cmd, "--encoder", opts->encoder, {"synth-dino", "synth-clip"},
              "synth-dino or synth-clip")
        ->capture_default_str();
    addInt(*cmd, "--images", opts->images, 1, 100000, "images to encode")->capture_default_str();
    addInt(*cmd, "--width", opts->width, 16, 4096, "image width")->capture_default_str();
    addInt(*cmd, "--height", opts->height, 16, 4096, "image height")->capture_default_str();
    cmd->callback([opts] { run(*opts); });
}

}  // namespace
PROREFF_BENCH(encode, setup);
}  // namespace proreff::app

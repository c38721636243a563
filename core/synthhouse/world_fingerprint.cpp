#include "core/synthhouse/world_fingerprint.h"

#include <cmath>
#include <cstdio>

#include "core/features/encoder.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/generate_building.h"
#include "core/synthhouse/presets.h"
#include "core/synthhouse/synth_encoders.h"

namespace proreff {
namespace {

/// FNV-1a, 64 bit.
class Hasher {
  public:
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
    }
    void text(const std::string& s) {
        bytes(s.data(), s.size());
        integer(int64_t(s.size()));
    }
    void integer(int64_t v) { bytes(&v, sizeof v); }
    /// Rounded to `step` so the last bits of floating point do not matter.
    void quantized(double v, double step) { integer(int64_t(std::llround(v / step))); }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
        return buf;
    }

  private:
    uint64_t h_ = 1469598103934665603ull;
};

}  // namespace

std::string worldFingerprint(const std::string& preset, uint64_t seed) {
    Hasher h;
    for (const BuildingPlan& plan : presetPlan(preset, seed)) {
        const SynthBuilding b = generateBuilding(plan.spec, plan.seed);
        h.text(b.scan);
        for (const Viewpoint& v : b.viewpoints) {
            h.text(v.id);
            for (int i = 0; i < 3; ++i) h.quantized(v.position()(i), 1e-3);
        }
        for (const HouseObject& o : b.house.objects) {
            h.integer(o.category);
            for (int i = 0; i < 3; ++i) {
                h.quantized(o.center(i), 1e-3);
                h.quantized(o.radii(i), 1e-3);
            }
        }
    }
    return h.hex();
}

std::string encoderFingerprint(const std::string& spec, const SynthEncoderKnobs& knobs) {
    const auto encoder = createWorldEncoder(spec, 0, knobs);
    Hasher h;
    h.text(encoder->name());
    h.integer(encoder->dim());
    h.integer(encoder->gridRows());
    h.integer(encoder->gridCols());
    for (float knob : {knobs.noiseScale, knobs.priorStrength, knobs.distractorRate})
        h.quantized(knob, 1e-6);
    for (const CategoryInfo& c : synthCatalogue().categories) {
        const Eigen::VectorXf e = encoder->encodeText(c.name);
        for (int i = 0; i < e.size(); ++i) h.quantized(e(i), 1e-4);
    }
    return h.hex();
}

}  // namespace proreff

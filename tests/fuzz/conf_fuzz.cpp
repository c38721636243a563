// libFuzzer target for parseCameraConf. Any input must either parse or throw DataError; whatever
// parses must survive formatCameraConf -> parseCameraConf unchanged.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/errors.h"
#include "core/matterport/camera_conf.h"

using namespace proreff;

namespace {

bool same(const CameraConf& a, const CameraConf& b) {
    if (a.dataset != b.dataset || a.depthDirectory != b.depthDirectory ||
        a.colorDirectory != b.colorDirectory || a.images.size() != b.images.size())
        return false;
    for (size_t i = 0; i < a.images.size(); ++i) {
        const ConfImage &x = a.images[i], &y = b.images[i];
        if (x.depthName != y.depthName || x.colorName != y.colorName || x.pano != y.pano ||
            x.camera != y.camera || x.yaw != y.yaw || x.intrinsics.fx != y.intrinsics.fx ||
            x.intrinsics.fy != y.intrinsics.fy || x.intrinsics.cx != y.intrinsics.cx ||
            x.intrinsics.cy != y.intrinsics.cy || x.camToWorld != y.camToWorld)
            return false;
        if (a.imagesOf(x.pano).empty()) return false;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    CameraConf conf;
    try {
        conf = parseCameraConf(text, "fuzz.conf");
    } catch (const DataError&) {
        return 0;
    }
    const std::string again = formatCameraConf(conf, "fuzz.conf");
    if (!same(conf, parseCameraConf(again, "again.conf"))) std::abort();
    return 0;
}

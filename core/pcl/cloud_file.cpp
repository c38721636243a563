#include "core/pcl/cloud_file.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cstring>
#include <set>

#include "core/errors.h"
#include "core/io/atomic_file.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

bool validName(const std::string& name) {
    if (name.empty() || name == "x" || name == "y" || name == "z" || name == "rgb") return false;
    for (char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return true;
}

pcl::PCLPointField floatField(const std::string& name, uint32_t offset) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    return f;
}

pcl::PCLPointCloud2 toPcl(const CloudExport& cloud) {
    const size_t n = cloud.positions.size();
    if (!cloud.colors.empty() && cloud.colors.size() != n)
        throw UsageError("cloud export: " + std::to_string(cloud.colors.size()) + " colours for " +
                         std::to_string(n) + " points");
    std::set<std::string> names;
    for (const CloudScalar& s : cloud.scalars) {
        if (!validName(s.name))
            throw UsageError("cloud export: bad scalar name '" + s.name +
                             "' (letters, digits and _, not x, y, z or rgb)");
        if (!names.insert(s.name).second)
            throw UsageError("cloud export: scalar '" + s.name + "' given twice");
        if (s.values.size() != n)
            throw UsageError("cloud export: scalar '" + s.name + "' has " +
                             std::to_string(s.values.size()) + " values for " + std::to_string(n) +
                             " points");
    }
    pcl::PCLPointCloud2 out;
    uint32_t offset = 0;
    for (const char* axis : {"x", "y", "z"})
        out.fields.push_back(floatField(axis, offset)), offset += 4;
    const bool rgb = !cloud.colors.empty();
    if (rgb) out.fields.push_back(floatField("rgb", offset)), offset += 4;
    for (const CloudScalar& s : cloud.scalars)
        out.fields.push_back(floatField(s.name, offset)), offset += 4;
    out.height = 1;
    out.width = uint32_t(n);
    out.point_step = offset;
    out.row_step = offset * uint32_t(n);
    out.is_dense = false;
    out.data.resize(size_t(out.row_step));
    for (size_t i = 0; i < n; ++i) {
        uint8_t* p = out.data.data() + i * offset;
        std::memcpy(p, cloud.positions[i].data(), 12);
        size_t at = 12;
        if (rgb) {  // PCL's packed colour: 0x00RRGGBB in the bits of a float
            const auto& c = cloud.colors[i];
            const uint32_t packed = uint32_t(c[0]) << 16 | uint32_t(c[1]) << 8 | uint32_t(c[2]);
            std::memcpy(p + at, &packed, 4);
            at += 4;
        }
        for (const CloudScalar& s : cloud.scalars) {
            std::memcpy(p + at, &s.values[i], 4);
            at += 4;
        }
    }
    return out;
}

}  // namespace

void writeCloudFile(const fs::path& file, const CloudExport& cloud, bool ascii) {
    const std::string ext = file.extension().string();
    if (ext != ".pcd" && ext != ".ply")
        throw UsageError(file.string() + ": a cloud file ends in .pcd or .ply");
    const pcl::PCLPointCloud2 pc = toPcl(cloud);
    // PCL writes by file name and does not report a short write (a full disk): it writes the
    // policy-checked temporary file, which is read back before it replaces the previous one.
    std::error_code ec;
    if (file.has_parent_path() && !fs::is_directory(file.parent_path(), ec))
        throw DataError(file.string(),
                        "its folder " + file.parent_path().string() + " does not exist");
    AtomicFileWriter out(file);
    int rc = -1;
    try {
        rc = ext == ".pcd"
                 ? pcl::io::savePCDFile(out.tempPath().string(), pc, Eigen::Vector4f::Zero(),
                                        Eigen::Quaternionf::Identity(), !ascii)
                 : pcl::io::savePLYFile(out.tempPath().string(), pc, Eigen::Vector4f::Zero(),
                                        Eigen::Quaternionf::Identity(), !ascii, false);
    } catch (const std::exception& e) {
        throw DataError(file.string(), std::string("cannot write the cloud: ") + e.what());
    }
    if (rc != 0) throw DataError(file.string(), "cannot write the cloud (PCL's writer failed)");
    out.adoptWrittenByName();
    pcl::PCLPointCloud2 back;
    int read = -1;
    try {
        read = ext == ".pcd" ? pcl::io::loadPCDFile(out.tempPath().string(), back)
                             : pcl::io::loadPLYFile(out.tempPath().string(), back);
    } catch (const std::exception&) {
        read = -1;
    }
    if (read < 0 || size_t(back.width) * back.height != cloud.positions.size())
        throw DataError(file.string(),
                        "the cloud was not written whole (is the disk full?); the "
                        "previous file is kept");
    out.commit();
}

}  // namespace proreff

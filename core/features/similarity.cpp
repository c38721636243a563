#include "core/features/similarity.h"

#include <algorithm>

#include "core/io/float16.h"
#include "core/util/parallel.h"

namespace proreff {

std::vector<float> cosineToQueryHalf(const uint16_t* embeddings, size_t n,
                                     const Eigen::VectorXf& query) {
    const Eigen::VectorXf q = query.normalized();
    const auto dim = static_cast<size_t>(q.size());
    std::vector<float> out(n);
    constexpr size_t kBlock = 4096;
    parallelFor((n + kBlock - 1) / kBlock, [&](size_t b) {
        const size_t begin = b * kBlock, end = std::min(n, begin + kBlock);
        Eigen::MatrixXf block(static_cast<Eigen::Index>(dim), Eigen::Index(end - begin));
        halvesToFloats(embeddings + begin * dim, block.data(), (end - begin) * dim);
        Eigen::Map<Eigen::VectorXf>(out.data() + begin, Eigen::Index(end - begin)) =
            block.transpose() * q;
    });
    return out;
}

}  // namespace proreff

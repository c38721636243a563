#pragma once
// Cosine similarity of stored (unit, float16) embeddings to a query embedding.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace proreff {

/// s[i] = <e_i, q / |q|> for n row-major float16 embeddings of width q.size(). Multi-threaded.
std::vector<float> cosineToQueryHalf(const uint16_t* embeddings, size_t n,
                                     const Eigen::VectorXf& query);

}  // namespace proreff

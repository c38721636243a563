#pragma once
// The hot loops of clustering on raw row-major buffers. Implemented in cluster_kernel_body.inc,
// built with -O3 for AVX2 + FMA and for AVX-512 under private Eigen namespaces (see
// core/CMakeLists.txt) and chosen at run time (core/util/cpu_features.h), so no Eigen type
// crosses this header. Every function is single-threaded; callers split rows into blocks.
#include <cstddef>

namespace proreff::cluster_kernel {

/// Scales each of the n rows (dim floats, contiguous) to unit length in place. Returns the index
/// of the first row whose norm is zero or not finite (that row is left as it is), or n if none.
size_t normalizeRows(float* rows, size_t n, int dim);

/// out[i * count + j] = <rows[i], vecs[j]> for n contiguous rows and count contiguous vectors.
void dotsWithRows(const float* rows, size_t n, int dim, const float* vecs, int count, float* out);

/// Assigns each of the n rows to the centroid (k contiguous unit rows) of largest dot product;
/// ties go to the lower index; best[i] gets the index. Optional outputs (null to skip):
/// cosine[i] = <x, c> / |x|; angle[i] = the geodesic angle in radians between x / |x| and c:
/// 2 asin(|x / |x| - c| / 2) when the cosine exceeds 0.99 (arccos of a float dot product is off
/// by up to ~3e-4 there), arccos of the cosine otherwise (error ~1e-6 / sin(angle) <= ~1e-5). Both
/// are NaN when |x| is zero or not finite. When sums is non-null (k x dim, row-major) every row,
/// scaled to unit length, is added to the row of its centroid.
void assignRows(const float* rows, size_t n, int dim, const float* centroids, int k, int* best,
                float* cosine, float* angle, float* sums);

/// The angle 2 asin(|a - b| / 2) between two unit vectors of dim floats, in radians.
float unitAngle(const float* a, const float* b, int dim);

}  // namespace proreff::cluster_kernel

// The clustering kernel (cluster_kernel_body.inc) built for AVX2 (core/CMakeLists.txt).
#define PROREFF_KERNEL_NS avx2
#define Eigen proreff_cluster_eigen_avx2
#include "core/cluster/cluster_kernel_body.inc"

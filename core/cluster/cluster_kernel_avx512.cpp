// The clustering kernel (cluster_kernel_body.inc) built for AVX512 (core/CMakeLists.txt).
#define PROREFF_KERNEL_NS avx512
#define Eigen proreff_cluster_eigen_avx512
#include "core/cluster/cluster_kernel_body.inc"

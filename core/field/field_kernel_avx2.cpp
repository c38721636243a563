// The field kernel (field_kernel_body.inc) built for AVX2 (core/CMakeLists.txt).
#define PROREFF_KERNEL_NS field_avx2
#define Eigen proreff_field_eigen_avx2
#include "core/field/field_kernel_body.inc"

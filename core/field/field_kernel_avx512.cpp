// The field kernel (field_kernel_body.inc) built for AVX512 (core/CMakeLists.txt).
#define PROREFF_KERNEL_NS field_avx512
#define Eigen proreff_field_eigen_avx512
#include "core/field/field_kernel_body.inc"

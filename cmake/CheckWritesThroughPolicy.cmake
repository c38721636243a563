# cmake -DROOT=<repo> -P CheckWritesThroughPolicy.cmake
# Fails when code outside core/io's writers opens a file for writing, renames or truncates one, or
# reads a file around core/io's readers: every write must go through the output policy
# (core/io/output_policy.h) and every read must be recorded by it.
set(pattern "std::ofstream|std::fstream|[^a-z_]fopen[(]|freopen|fwrite[(]|cv::imwrite|stbi_write|savePCDFile|savePLYFile|O_WRONLY|O_RDWR|O_CREAT|fs::rename|std::rename|filesystem::rename|fs::copy|copy_file|resize_file|std::ifstream|cv::imread")
# The writers and readers themselves, and PCL's writer, which writes the temporary file the
# policy checked (core/pcl/cloud_file.cpp).
set(allowed core/io/atomic_file.cpp core/io/json_lines.cpp core/io/file_lock.cpp
            core/io/output_policy.cpp core/io/file_bytes.cpp core/pcl/cloud_file.cpp)
file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/core/*.cpp ${ROOT}/core/*.h ${ROOT}/app/*.cpp
     ${ROOT}/app/*.h ${ROOT}/renderer/*.cpp ${ROOT}/renderer/*.h)
set(found "")
foreach(f ${sources})
  list(FIND allowed ${f} i)
  if(NOT i EQUAL -1)
    continue()
  endif()
  file(STRINGS ${ROOT}/${f} lines REGEX "${pattern}")
  foreach(line ${lines})
    string(STRIP "${line}" line)
    if(line MATCHES "^//")
      continue()
    endif()
    string(APPEND found "\n  ${f}: ${line}")
  endforeach()
endforeach()
if(found)
  message(FATAL_ERROR "files written or read around core/io's policy-checked writers:${found}")
endif()
list(LENGTH sources n)
message(STATUS "${n} sources: every write goes through core/io's writers")

// The version of this build: its git describe, written at build time (cmake/version.cmake). Summaries
// and checkpoints carry it (a checkpoint resumes only in the version that wrote it).
#pragma once

namespace exitflow {

const char* version();  // run.cpp

}  // namespace exitflow

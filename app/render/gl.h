#pragma once
// The one place that includes the GL loader: epoxy first, then GLFW without its own GL header.
#include <epoxy/gl.h>
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>

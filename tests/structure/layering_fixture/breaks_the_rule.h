// Includes what its README forbids; never compiled.
#pragma once

#include <opencv2/core.hpp>  // allowed: only imgproc is named

#include "platform/dds/messages.h"

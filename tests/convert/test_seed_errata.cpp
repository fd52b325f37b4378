#include "gimbal_test/support.hpp"

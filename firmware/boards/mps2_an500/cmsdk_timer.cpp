#include "cmsdk_timer.hpp"

namespace sextant::board {

void CmsdkTimer::start() {
  reg(kCtrl) = 0;  // stopped while it is loaded
  reg(kReload) = 0xFFFFFFFFu;
  reg(kValue) = 0xFFFFFFFFu;
  reg(kIntClear) = 1;
  reg(kCtrl) = kCtrlEnable;
}

}  // namespace sextant::board

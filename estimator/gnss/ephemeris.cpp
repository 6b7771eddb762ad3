#include "estimator/gnss/ephemeris.hpp"

#include <stdexcept>
#include <string>

namespace gf::gnss {

GnssSystem systemFromLetter(char c) {
  switch (c) {
    case 'G': case ' ': return GnssSystem::GPS;
    case 'E': return GnssSystem::Galileo;
    case 'C': return GnssSystem::BeiDou;
    case 'R': return GnssSystem::GLONASS;
    case 'J': return GnssSystem::QZSS;
    default: throw std::invalid_argument(std::string("unknown GNSS system letter '") + c + "'");
  }
}

char systemLetter(GnssSystem s) {
  switch (s) {
    case GnssSystem::GPS: return 'G';
    case GnssSystem::Galileo: return 'E';
    case GnssSystem::BeiDou: return 'C';
    case GnssSystem::GLONASS: return 'R';
    case GnssSystem::QZSS: return 'J';
  }
  return '?';
}

}  // namespace gf::gnss

// Placeholder so the library has a source until the simulator lands.
namespace gf::sim { int placeholder_symbol = 0; }

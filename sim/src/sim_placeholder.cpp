// Skeleton translation unit: the simulator issue replaces it.
namespace burin::sim {}

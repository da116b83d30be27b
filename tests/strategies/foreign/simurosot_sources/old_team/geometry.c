/* Plain C, as some teams had: an implicit int, which C (unlike C++) still accepts. */
#include <math.h>
#include "geometry.h"

static scale = 1;

double Distance(double x1, double y1, double x2, double y2) {
  return scale * sqrt((x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1));
}

double AngleTo(double x1, double y1, double x2, double y2) {
  return atan2(y2 - y1, x2 - x1) * 180.0 / 3.14159265358979;
}

#ifndef GEOMETRY_H
#define GEOMETRY_H
#ifdef __cplusplus
extern "C" {
#endif
double Distance(double x1, double y1, double x2, double y2);
double AngleTo(double x1, double y1, double x2, double y2);
#ifdef __cplusplus
}
#endif
#endif

// Stand-in for FIRASim's include/graphics.h (OpenGL drawing): the physics classes only
// hand their bodies to CGraphics for drawing, which this harness never does. Every member
// is a no-op, and the handful of OpenGL calls in CRobot::drawLabel (never called) are
// too.
#pragma once

using GLuint = unsigned int;
using GLenum = unsigned int;

enum : GLenum {
  GL_BLEND,
  GL_FLAT,
  GL_LIGHTING,
  GL_ONE_MINUS_SRC_ALPHA,
  GL_QUADS,
  GL_SRC_ALPHA
};

template <typename... A>
void glBegin(A&&...) {}
template <typename... A>
void glBlendFunc(A&&...) {}
template <typename... A>
void glDisable(A&&...) {}
template <typename... A>
void glEnable(A&&...) {}
template <typename... A>
void glEnd(A&&...) {}
template <typename... A>
void glPopMatrix(A&&...) {}
template <typename... A>
void glPushMatrix(A&&...) {}
template <typename... A>
void glShadeModel(A&&...) {}
template <typename... A>
void glTexCoord2f(A&&...) {}
template <typename... A>
void glVertex3f(A&&...) {}

class QImage;

class CGraphics {
 public:
  template <typename... A>
  void drawBox(A&&...) {}
  template <typename... A>
  void drawBox_TopTextured(A&&...) {}
  template <typename... A>
  void drawCylinder(A&&...) {}
  template <typename... A>
  void drawCylinder_TopTextured(A&&...) {}
  template <typename... A>
  void drawGround(A&&...) {}
  template <typename... A>
  void drawSSLGround(A&&...) {}
  template <typename... A>
  void drawSphere(A&&...) {}
  template <typename... A>
  void noTexture(A&&...) {}
  template <typename... A>
  void setColor(A&&...) {}
  template <typename... A>
  void useTexture(A&&...) {}
  template <typename... A>
  void setTransform(A&&...) {}
  template <typename... A>
  void getCameraForward(A&&...) {}
  template <typename... A>
  void getCameraRight(A&&...) {}
  template <typename... A>
  void getFrustum(A&&...) {}
  template <typename... A>
  void getViewpoint(A&&...) {}
  int getWidth() { return 1; }
  int getHeight() { return 1; }
};

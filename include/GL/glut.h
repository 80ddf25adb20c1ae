/* litgl: GLUT, headless (see GL/freeglut_std.h). */
#ifndef __GLUT_H__
#define __GLUT_H__
#include <GL/freeglut_std.h>
#endif

/* litgl: freeglut's extensions are declared with the rest in GL/freeglut_std.h. */
#ifndef __FREEGLUT_EXT_H__
#define __FREEGLUT_EXT_H__
#include <GL/freeglut_std.h>
#endif

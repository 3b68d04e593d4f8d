/* bench_teapots.c: the Red Book's teapots.c drawn the same way (24 glutSolidTeapot(1.0) from one display
 * list, each after its own glTranslatef and glMaterialfv, under glOrtho, one directional light), for
 * `python -m app.bench --only import`: how long `lighting-lab import` takes for a 24-object program.
 * Window 500x600. With LIGHTING_LAB_FRAME=FILE.ppm it writes its first frame there and exits.
 * Build: cc bench_teapots.c -o bench_teapots -lglut -lGLU -lGL -lm
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
static GLuint teapotList;
static void dump(void){const char*f=getenv("LIGHTING_LAB_FRAME");if(!f)return;int w=glutGet(GLUT_WINDOW_WIDTH),h=glutGet(GLUT_WINDOW_HEIGHT);unsigned char*p=malloc(w*h*3);glPixelStorei(GL_PACK_ALIGNMENT,1);glReadBuffer(GL_BACK);glReadPixels(0,0,w,h,GL_RGB,GL_UNSIGNED_BYTE,p);FILE*o=fopen(f,"wb");fprintf(o,"P6\n%d %d\n255\n",w,h);for(int y=h-1;y>=0;y--)fwrite(p+y*w*3,1,w*3,o);fclose(o);exit(0);}
static void init(void){
 GLfloat ambient[]={0,0,0,1},diffuse[]={1,1,1,1},position[]={0,3,3,0},lmodel_ambient[]={0.2,0.2,0.2,1},local_view[]={0};
 glLightfv(GL_LIGHT0,GL_AMBIENT,ambient);glLightfv(GL_LIGHT0,GL_DIFFUSE,diffuse);glLightfv(GL_LIGHT0,GL_POSITION,position);
 glLightModelfv(GL_LIGHT_MODEL_AMBIENT,lmodel_ambient);glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER,local_view);
 glFrontFace(GL_CW);glEnable(GL_LIGHTING);glEnable(GL_LIGHT0);glEnable(GL_AUTO_NORMAL);glEnable(GL_NORMALIZE);glEnable(GL_DEPTH_TEST);
 teapotList=glGenLists(1);glNewList(teapotList,GL_COMPILE);glutSolidTeapot(1.0);glEndList();}
static void renderTeapot(GLfloat x,GLfloat y,GLfloat ar,GLfloat ag,GLfloat ab,GLfloat dr,GLfloat dg,GLfloat db,GLfloat sr,GLfloat sg,GLfloat sb,GLfloat shine){
 GLfloat mat[4];glPushMatrix();glTranslatef(x,y,0.0);
 mat[0]=ar;mat[1]=ag;mat[2]=ab;mat[3]=1;glMaterialfv(GL_FRONT,GL_AMBIENT,mat);
 mat[0]=dr;mat[1]=dg;mat[2]=db;glMaterialfv(GL_FRONT,GL_DIFFUSE,mat);
 mat[0]=sr;mat[1]=sg;mat[2]=sb;glMaterialfv(GL_FRONT,GL_SPECULAR,mat);
 glMaterialf(GL_FRONT,GL_SHININESS,shine*128.0);glCallList(teapotList);glPopMatrix();}
static void display(void){glClear(GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT);
 for(int i=0;i<24;i++){float x=2.0+4.0*(i/6),y=2.0+3.0*(i%6); renderTeapot(x,y,0.05*(i%4),0.1,0.2,0.1+0.03*i,0.5,0.9-0.03*i,0.7,0.6,0.5,0.1+0.03*i);}
 glFlush(); dump(); glutSwapBuffers();}
static void reshape(int w,int h){glViewport(0,0,w,h);glMatrixMode(GL_PROJECTION);glLoadIdentity();
 if(w<=h)glOrtho(0.0,16.0,0.0,16.0*(GLfloat)h/(GLfloat)w,-10.0,10.0);else glOrtho(0.0,16.0*(GLfloat)w/(GLfloat)h,0.0,16.0,-10.0,10.0);glMatrixMode(GL_MODELVIEW);}
int main(int c,char**v){glutInit(&c,v);glutInitDisplayMode(GLUT_DOUBLE|GLUT_RGB|GLUT_DEPTH);glutInitWindowSize(500,600);glutCreateWindow("tp");init();glutReshapeFunc(reshape);glutDisplayFunc(display);glutMainLoop();return 0;}

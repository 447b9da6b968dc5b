/* DO NOT EDIT: golden file of generated C, checked by
   tests/golden/test_codegen_golden.py.
   Generator: casadi.CodeGenerator, then symrv.numeric.extrapolation._DRIVER and _OUTPUT_DRIVER (ExtrapolationIntegrator).
   Content: the simulator's full 6-DOF right-hand side and outputs (symrv.simulate, mode 'full', flat Earth, constant density).
   Regenerate: pytest tests/golden/test_codegen_golden.py --update-golden
   (written with CasADi 3.8.2; only the text below the header is
   compared). */
/* ---- end of golden-file header; the generated code follows unchanged ---- */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) symrv_ode_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

#ifndef casadi_nan
  #define casadi_nan NAN
#endif

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void symrv_ode_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int symrv_ode_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int symrv_ode_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {13, 1, 1};
static const casadi_int casadi_s1[3] = {31, 1, 1};
static const casadi_int casadi_s2[3] = {1, 1, 1};
static const casadi_int casadi_s3[3] = {27, 1, 1};

/* symrv_ode:(x[13],theta[31],t)->(xdot[13]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40;
  a00=arg[0]? arg[0][7] : 0;
  a01=arg[0]? arg[0][3] : 0;
  a02=casadi_sq(a01);
  a03=arg[0]? arg[0][4] : 0;
  a04=casadi_sq(a03);
  a05=(a02+a04);
  a06=arg[0]? arg[0][5] : 0;
  a07=casadi_sq(a06);
  a05=(a05+a07);
  a08=arg[0]? arg[0][6] : 0;
  a09=casadi_sq(a08);
  a05=(a05+a09);
  a10=(a00/a05);
  a11=(a02+a04);
  a11=(a11-a07);
  a11=(a11-a09);
  a10=(a10*a11);
  a11=arg[0]? arg[0][8] : 0;
  a12=(a11/a05);
  a13=-2.;
  a14=(a13*a01);
  a14=(a14*a08);
  a15=(2.*a03);
  a15=(a15*a06);
  a14=(a14+a15);
  a12=(a12*a14);
  a10=(a10+a12);
  a12=arg[0]? arg[0][9] : 0;
  a14=(a12/a05);
  a16=(2.*a01);
  a16=(a16*a06);
  a17=(2.*a03);
  a17=(a17*a08);
  a16=(a16+a17);
  a14=(a14*a16);
  a10=(a10+a14);
  if (res[0]!=0) res[0][0]=a10;
  a10=(a00/a05);
  a14=(2.*a01);
  a14=(a14*a08);
  a14=(a14+a15);
  a10=(a10*a14);
  a14=(a11/a05);
  a15=(a02+a07);
  a15=(a15-a04);
  a15=(a15-a09);
  a14=(a14*a15);
  a10=(a10+a14);
  a14=(a12/a05);
  a15=(a13*a01);
  a15=(a15*a03);
  a16=(2.*a06);
  a16=(a16*a08);
  a15=(a15+a16);
  a14=(a14*a15);
  a10=(a10+a14);
  if (res[0]!=0) res[0][1]=a10;
  a10=(a00/a05);
  a14=(a13*a01);
  a14=(a14*a06);
  a14=(a14+a17);
  a10=(a10*a14);
  a17=(a11/a05);
  a15=(2.*a01);
  a15=(a15*a03);
  a15=(a15+a16);
  a17=(a17*a15);
  a10=(a10+a17);
  a17=(a12/a05);
  a16=(a02+a09);
  a16=(a16-a04);
  a16=(a16-a07);
  a17=(a17*a16);
  a10=(a10+a17);
  if (res[0]!=0) res[0][2]=a10;
  a10=-5.0000000000000000e-01;
  a17=(a10*a03);
  a18=arg[0]? arg[0][10] : 0;
  a17=(a17*a18);
  a19=(a10*a06);
  a20=arg[0]? arg[0][11] : 0;
  a19=(a19*a20);
  a17=(a17+a19);
  a19=(a10*a08);
  a21=arg[0]? arg[0][12] : 0;
  a19=(a19*a21);
  a17=(a17+a19);
  a19=arg[1]? arg[1][30] : 0;
  a22=(a01*a19);
  a23=1.;
  a23=(a23-a02);
  a23=(a23-a04);
  a23=(a23-a07);
  a23=(a23-a09);
  a22=(a22*a23);
  a17=(a17+a22);
  if (res[0]!=0) res[0][3]=a17;
  a17=5.0000000000000000e-01;
  a22=(a17*a01);
  a22=(a22*a18);
  a09=(a17*a06);
  a09=(a09*a21);
  a22=(a22+a09);
  a09=(a10*a08);
  a09=(a09*a20);
  a22=(a22+a09);
  a09=(a03*a19);
  a09=(a09*a23);
  a22=(a22+a09);
  if (res[0]!=0) res[0][4]=a22;
  a22=(a17*a01);
  a22=(a22*a20);
  a09=(a17*a08);
  a09=(a09*a18);
  a22=(a22+a09);
  a09=(a10*a03);
  a09=(a09*a21);
  a22=(a22+a09);
  a09=(a06*a19);
  a09=(a09*a23);
  a22=(a22+a09);
  if (res[0]!=0) res[0][5]=a22;
  a01=(a17*a01);
  a01=(a01*a21);
  a03=(a17*a03);
  a03=(a03*a20);
  a01=(a01+a03);
  a06=(a10*a06);
  a06=(a06*a18);
  a01=(a01+a06);
  a08=(a08*a19);
  a08=(a08*a23);
  a01=(a01+a08);
  if (res[0]!=0) res[0][6]=a01;
  a01=(a21*a11);
  a08=(a20*a12);
  a01=(a01-a08);
  a08=arg[1]? arg[1][29] : 0;
  a23=(a08/a05);
  a23=(a23*a14);
  a01=(a01+a23);
  a23=arg[1]? arg[1][12] : 0;
  a14=(a10*a23);
  a19=arg[1]? arg[1][10] : 0;
  a14=(a14*a19);
  a06=arg[1]? arg[1][11] : 0;
  a14=(a14*a06);
  a03=arg[1]? arg[1][0] : 0;
  a14=(a14/a03);
  a22=casadi_sq(a00);
  a09=casadi_sq(a11);
  a22=(a22+a09);
  a09=casadi_sq(a12);
  a22=(a22+a09);
  a14=(a14*a22);
  a01=(a01+a14);
  if (res[0]!=0) res[0][7]=a01;
  a14=(a18*a12);
  a09=(a21*a00);
  a14=(a14-a09);
  a09=(a08/a05);
  a09=(a09*a15);
  a14=(a14+a09);
  a09=(a17*a19);
  a09=(a09*a06);
  a09=(a09/a03);
  a15=arg[1]? arg[1][27] : 0;
  a07=arg[1]? arg[1][13] : 0;
  a07=(a07*a11);
  a04=sqrt(a22);
  a07=(a07/a04);
  a15=(a15+a07);
  a09=(a09*a15);
  a09=(a09*a22);
  a14=(a14+a09);
  if (res[0]!=0) res[0][8]=a14;
  a09=(a20*a00);
  a07=(a18*a11);
  a09=(a09-a07);
  a08=(a08/a05);
  a08=(a08*a16);
  a09=(a09+a08);
  a08=(a17*a19);
  a08=(a08*a06);
  a08=(a08/a03);
  a03=arg[1]? arg[1][28] : 0;
  a16=arg[1]? arg[1][14] : 0;
  a16=(a16*a12);
  a16=(a16/a04);
  a03=(a03+a16);
  a08=(a08*a03);
  a08=(a08*a22);
  a09=(a09+a08);
  if (res[0]!=0) res[0][9]=a09;
  a08=arg[1]? arg[1][2] : 0;
  a16=arg[1]? arg[1][3] : 0;
  a05=(a08*a16);
  a07=arg[1]? arg[1][6] : 0;
  a02=casadi_sq(a07);
  a05=(a05-a02);
  a24=(a20*a08);
  a25=arg[1]? arg[1][4] : 0;
  a26=(a25*a18);
  a24=(a24-a26);
  a26=(a07*a21);
  a24=(a24-a26);
  a26=(a21*a24);
  a27=(a21*a16);
  a28=arg[1]? arg[1][5] : 0;
  a29=(a28*a18);
  a27=(a27-a29);
  a29=(a07*a20);
  a27=(a27-a29);
  a29=(a20*a27);
  a26=(a26-a29);
  a29=arg[1]? arg[1][8] : 0;
  a30=(a17*a29);
  a30=(a30*a19);
  a30=(a30*a06);
  a30=(a30*a15);
  a30=(a30*a22);
  a26=(a26+a30);
  a30=(a17*a19);
  a15=arg[1]? arg[1][9] : 0;
  a30=(a30*a15);
  a30=(a30*a06);
  a31=arg[1]? arg[1][24] : 0;
  a32=arg[1]? arg[1][23] : 0;
  a32=(a17*a32);
  a32=(a32*a18);
  a32=(a32*a15);
  a32=(a32/a04);
  a31=(a31+a32);
  a30=(a30*a31);
  a30=(a30*a22);
  a26=(a26+a30);
  a30=arg[1]? arg[1][7] : 0;
  a31=(a10*a30);
  a31=(a31*a19);
  a31=(a31*a06);
  a31=(a31*a03);
  a31=(a31*a22);
  a26=(a26+a31);
  a05=(a05*a26);
  a31=(a25*a07);
  a03=(a28*a08);
  a31=(a31+a03);
  a03=arg[1]? arg[1][1] : 0;
  a32=(a18*a03);
  a33=(a25*a20);
  a32=(a32-a33);
  a33=(a28*a21);
  a32=(a32-a33);
  a33=(a20*a32);
  a24=(a18*a24);
  a33=(a33-a24);
  a24=(a17*a19);
  a24=(a24*a15);
  a24=(a24*a06);
  a34=arg[1]? arg[1][26] : 0;
  a35=arg[1]? arg[1][16] : 0;
  a35=(a35*a11);
  a35=(a35/a04);
  a34=(a34+a35);
  a35=(a17*a15);
  a35=(a35/a04);
  a36=arg[1]? arg[1][18] : 0;
  a36=(a36*a21);
  a37=arg[1]? arg[1][20] : 0;
  a37=(a37/a22);
  a38=sqrt(a22);
  a39=(a38*a14);
  a40=(a11/a04);
  a00=(a00*a01);
  a14=(a11*a14);
  a00=(a00+a14);
  a14=(a12*a09);
  a00=(a00+a14);
  a40=(a40*a00);
  a39=(a39-a40);
  a37=(a37*a39);
  a36=(a36+a37);
  a37=arg[1]? arg[1][22] : 0;
  a37=(a37*a18);
  a37=(a37*a12);
  a37=(a37/a04);
  a36=(a36+a37);
  a35=(a35*a36);
  a34=(a34+a35);
  a24=(a24*a34);
  a24=(a24*a22);
  a33=(a33+a24);
  a10=(a10*a23);
  a10=(a10*a30);
  a10=(a10*a19);
  a10=(a10*a06);
  a10=(a10*a22);
  a33=(a33+a10);
  a10=(a31*a33);
  a05=(a05+a10);
  a10=(a25*a16);
  a30=(a28*a07);
  a10=(a10+a30);
  a27=(a18*a27);
  a21=(a21*a32);
  a27=(a27-a21);
  a23=(a17*a23);
  a23=(a23*a29);
  a23=(a23*a19);
  a23=(a23*a06);
  a23=(a23*a22);
  a27=(a27+a23);
  a19=(a17*a19);
  a19=(a19*a15);
  a19=(a19*a06);
  a06=arg[1]? arg[1][25] : 0;
  a23=arg[1]? arg[1][15] : 0;
  a23=(a23*a12);
  a23=(a23/a04);
  a06=(a06+a23);
  a17=(a17*a15);
  a17=(a17/a04);
  a15=arg[1]? arg[1][17] : 0;
  a15=(a15*a20);
  a20=arg[1]? arg[1][19] : 0;
  a20=(a20/a22);
  a38=(a38*a09);
  a12=(a12/a04);
  a12=(a12*a00);
  a38=(a38-a12);
  a20=(a20*a38);
  a15=(a15+a20);
  a20=arg[1]? arg[1][21] : 0;
  a20=(a20*a18);
  a20=(a20*a11);
  a20=(a20/a04);
  a15=(a15+a20);
  a17=(a17*a15);
  a06=(a06+a17);
  a19=(a19*a06);
  a19=(a19*a22);
  a27=(a27+a19);
  a19=(a10*a27);
  a05=(a05+a19);
  a19=(a03*a08);
  a19=(a19*a16);
  a02=(a03*a02);
  a22=casadi_sq(a28);
  a06=(a08*a22);
  a02=(a02+a06);
  a06=casadi_sq(a25);
  a17=(a16*a06);
  a02=(a02+a17);
  a19=(a19-a02);
  a13=(a13*a25);
  a13=(a13*a28);
  a13=(a13*a07);
  a19=(a19+a13);
  a05=(a05/a19);
  if (res[0]!=0) res[0][10]=a05;
  a16=(a03*a16);
  a16=(a16-a22);
  a16=(a16*a27);
  a25=(a25*a28);
  a07=(a07*a03);
  a25=(a25+a07);
  a07=(a25*a33);
  a16=(a16+a07);
  a10=(a10*a26);
  a16=(a16+a10);
  a16=(a16/a19);
  if (res[0]!=0) res[0][11]=a16;
  a03=(a03*a08);
  a03=(a03-a06);
  a03=(a03*a33);
  a25=(a25*a27);
  a03=(a03+a25);
  a31=(a31*a26);
  a03=(a03+a31);
  a03=(a03/a19);
  if (res[0]!=0) res[0][12]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int symrv_ode(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int symrv_ode_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void symrv_ode_release(int mem) {
}

CASADI_SYMBOL_EXPORT void symrv_ode_incref(void) {
}

CASADI_SYMBOL_EXPORT void symrv_ode_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int symrv_ode_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int symrv_ode_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real symrv_ode_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* symrv_ode_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "theta";
    case 2: return "t";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* symrv_ode_name_out(casadi_int i) {
  switch (i) {
    case 0: return "xdot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* symrv_ode_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* symrv_ode_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int symrv_ode_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int symrv_ode_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* symrv_out:(x[13],theta[31],t)->(y[27]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
  a00=arg[0]? arg[0][9] : 0;
  a01=arg[0]? arg[0][7] : 0;
  a02=casadi_sq(a01);
  a03=arg[0]? arg[0][8] : 0;
  a04=casadi_sq(a03);
  a02=(a02+a04);
  a04=casadi_sq(a00);
  a02=(a02+a04);
  a04=sqrt(a02);
  a05=(a00/a04);
  a06=(a01/a04);
  a07=atan2(a05,a06);
  if (res[0]!=0) res[0][0]=a07;
  a07=(a03/a04);
  a08=-1.;
  a09=casadi_fmax(a07,a08);
  a10=1.;
  a09=casadi_fmin(a09,a10);
  a09=asin(a09);
  if (res[0]!=0) res[0][1]=a09;
  a07=casadi_sq(a07);
  a05=casadi_sq(a05);
  a07=(a07+a05);
  a07=sqrt(a07);
  a07=atan2(a07,a06);
  if (res[0]!=0) res[0][2]=a07;
  a07=arg[0]? arg[0][10] : 0;
  if (res[0]!=0) res[0][3]=a07;
  a06=arg[0]? arg[0][11] : 0;
  if (res[0]!=0) res[0][4]=a06;
  a06=arg[0]? arg[0][12] : 0;
  if (res[0]!=0) res[0][5]=a06;
  a06=arg[0]? arg[0][2] : 0;
  a05=(-a06);
  if (res[0]!=0) res[0][6]=a05;
  if (res[0]!=0) res[0][7]=a04;
  a05=5.0000000000000000e-01;
  a09=arg[1]? arg[1][11] : 0;
  a05=(a05*a09);
  a05=(a05*a02);
  if (res[0]!=0) res[0][8]=a05;
  if (res[0]!=0) res[0][9]=a09;
  a09=0.;
  a02=arg[1]? arg[1][15] : 0;
  a02=(a02*a05);
  a05=arg[1]? arg[1][10] : 0;
  a02=(a02*a05);
  a05=arg[1]? arg[1][9] : 0;
  a02=(a02*a05);
  a05=arg[1]? arg[1][2] : 0;
  a11=arg[1]? arg[1][3] : 0;
  a05=(a05+a11);
  a11=2.;
  a05=(a05/a11);
  a11=arg[1]? arg[1][1] : 0;
  a05=(a05-a11);
  a02=(a02/a05);
  a02=(-a02);
  a05=(a09<a02);
  a02=casadi_fmax(a02,a09);
  a02=sqrt(a02);
  a02=(a05?a02:0);
  a05=(!a05);
  a09=casadi_nan;
  a05=(a05?a09:0);
  a02=(a02+a05);
  if (res[0]!=0) res[0][10]=a02;
  a07=(a07/a02);
  if (res[0]!=0) res[0][11]=a07;
  a07=arg[0]? arg[0][4] : 0;
  a02=arg[0]? arg[0][3] : 0;
  a05=casadi_sq(a02);
  a09=casadi_sq(a07);
  a05=(a05+a09);
  a09=arg[0]? arg[0][5] : 0;
  a11=casadi_sq(a09);
  a05=(a05+a11);
  a11=arg[0]? arg[0][6] : 0;
  a12=casadi_sq(a11);
  a05=(a05+a12);
  a12=sqrt(a05);
  a12=(a07/a12);
  a13=sqrt(a05);
  a13=(a11/a13);
  a14=(a12*a13);
  a15=sqrt(a05);
  a15=(a02/a15);
  a16=sqrt(a05);
  a16=(a09/a16);
  a17=(a15*a16);
  a14=(a14-a17);
  a14=(2.*a14);
  a17=(a14*a01);
  a18=(a16*a13);
  a19=(a15*a12);
  a18=(a18+a19);
  a18=(2.*a18);
  a19=(a18*a03);
  a17=(a17+a19);
  a19=casadi_sq(a15);
  a20=casadi_sq(a12);
  a19=(a19-a20);
  a20=casadi_sq(a16);
  a19=(a19-a20);
  a20=casadi_sq(a13);
  a19=(a19+a20);
  a20=(a19*a00);
  a17=(a17+a20);
  a17=(a17/a04);
  a17=(-a17);
  a17=asin(a17);
  if (res[0]!=0) res[0][12]=a17;
  a17=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][13]=a17;
  a17=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][14]=a17;
  if (res[0]!=0) res[0][15]=a06;
  if (res[0]!=0) res[0][16]=a02;
  if (res[0]!=0) res[0][17]=a07;
  if (res[0]!=0) res[0][18]=a09;
  if (res[0]!=0) res[0][19]=a11;
  a05=sqrt(a05);
  if (res[0]!=0) res[0][20]=a05;
  if (res[0]!=0) res[0][21]=a01;
  if (res[0]!=0) res[0][22]=a03;
  if (res[0]!=0) res[0][23]=a00;
  a00=(a12*a16);
  a03=(a15*a13);
  a00=(a00+a03);
  a00=(2.*a00);
  a15=casadi_sq(a15);
  a12=casadi_sq(a12);
  a15=(a15+a12);
  a16=casadi_sq(a16);
  a15=(a15-a16);
  a13=casadi_sq(a13);
  a15=(a15-a13);
  a00=atan2(a00,a15);
  if (res[0]!=0) res[0][24]=a00;
  a14=(-a14);
  a14=casadi_fmax(a14,a08);
  a14=casadi_fmin(a14,a10);
  a14=asin(a14);
  if (res[0]!=0) res[0][25]=a14;
  a18=atan2(a18,a19);
  if (res[0]!=0) res[0][26]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int symrv_out(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int symrv_out_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void symrv_out_release(int mem) {
}

CASADI_SYMBOL_EXPORT void symrv_out_incref(void) {
}

CASADI_SYMBOL_EXPORT void symrv_out_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int symrv_out_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int symrv_out_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real symrv_out_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* symrv_out_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "theta";
    case 2: return "t";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* symrv_out_name_out(casadi_int i) {
  switch (i) {
    case 0: return "y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* symrv_out_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* symrv_out_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int symrv_out_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int symrv_out_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SYMRV_NX 13
#define SYMRV_NTH 31
#define SYMRV_KMAX 9
#define SYMRV_EXPORT __attribute__((visibility("default")))

typedef struct {
  const casadi_real* arg[3];
  casadi_real* res[1];
  casadi_int iw[0 + 1];
  casadi_real w[41 + 1];
  const casadi_real* theta;
  long long nfev;
} symrv_ctx;

static int symrv_f(symrv_ctx* c, double t, const double* x, double* dx) {
  casadi_real tt = t;
  c->arg[0] = x;
  c->arg[1] = c->theta;
  c->arg[2] = &tt;
  c->res[0] = dx;
  c->nfev++;
  return symrv_ode(c->arg, c->res, c->iw, c->w, 0);
}

static int symrv_finite(const double* x) {
  for (int i = 0; i < SYMRV_NX; ++i) if (!isfinite(x[i])) return 0;
  return 1;
}

/* One extrapolation step of size H from (t, x) with f0 = f(t, x).
   Fills T[j] (j = 0..k-1) and err[j]; returns the number of columns computed
   (stops at the first converged column j >= 1 or at kmax). */
static int symrv_gbs_step(symrv_ctx* c, double t, const double* x, const double* f0,
                          double H, int kmin, int kmax, double rtol, double atol,
                          double T[][SYMRV_NX], double* err, int* converged) {
  double z0[SYMRV_NX], z1[SYMRV_NX], z2[SYMRV_NX], fz[SYMRV_NX];
  *converged = 0;
  for (int j = 0; j < kmax; ++j) {
    int n = 2 * (j + 1);
    double h = H / n;
    for (int i = 0; i < SYMRV_NX; ++i) { z0[i] = x[i]; z1[i] = x[i] + h * f0[i]; }
    for (int m = 1; m < n; ++m) {
      if (symrv_f(c, t + m * h, z1, fz)) return -1;
      for (int i = 0; i < SYMRV_NX; ++i) {
        z2[i] = z0[i] + 2.0 * h * fz[i];
        z0[i] = z1[i];
        z1[i] = z2[i];
      }
    }
    /* Aitken-Neville: row j from the previous row R[0..j-1] */
    double N[SYMRV_KMAX][SYMRV_NX];
    memcpy(N[0], z1, sizeof z1);
    for (int k = 0; k < j; ++k) {
      double q = (double)(j + 1) / (double)(j - k);
      double ratio = q * q - 1.0;
      for (int i = 0; i < SYMRV_NX; ++i) N[k + 1][i] = N[k][i] + (N[k][i] - T[k][i]) / ratio;
    }
    memcpy(T, N, (size_t)(j + 1) * sizeof N[0]);
    double* row = T[j];
    double* prev_diag = T[j > 0 ? j - 1 : 0];
    if (j == 0) { err[0] = INFINITY; continue; }
    double s = 0.0;
    for (int i = 0; i < SYMRV_NX; ++i) {
      double sc = atol + rtol * fmax(fabs(x[i]), fabs(row[i]));
      double e = (row[i] - prev_diag[i]) / sc;
      s += e * e;
    }
    err[j] = sqrt(s / SYMRV_NX);
    if (!isfinite(err[j])) { err[j] = INFINITY; return j + 1; }
    if (j >= kmin && err[j] <= 1.0) { *converged = 1; return j + 1; }
  }
  return kmax;
}

/* Integrate from t0 through the increasing output times tout[0..nout-1].
   xout: nout rows of SYMRV_NX. info: [steps, rejected, nfev, t_reached, last_h].
   Returns 0 (done), 1 (max steps), 2 (step size underflow or non-finite state),
   3 (right-hand side error). Rows up to the last completed output are filled. */
SYMRV_EXPORT int symrv_extrapolate(const double* x0, const double* theta, double t0,
                                   const double* tout, long long nout, double rtol,
                                   double atol, double h0, long long max_steps,
                                   double* xout, double* info, long long* nout_done) {
  symrv_ctx c;
  c.theta = theta;
  c.nfev = 0;
  double x[SYMRV_NX], f0[SYMRV_NX];
  double T[SYMRV_KMAX][SYMRV_NX];
  double err[SYMRV_KMAX];
  memcpy(x, x0, sizeof x);
  double t = t0;
  double H = h0 > 0 ? h0 : 1e-3 * (tout[nout - 1] - t0);
  int k_target = 5;
  long long steps = 0, rejected = 0;
  int status = 0;
  long long iout = 0;
  *nout_done = 0;
  if (symrv_f(&c, t, x, f0)) { status = 3; goto done; }
  while (iout < nout) {
    double t_next = tout[iout];
    if (t_next - t <= 1e-15 * fmax(1.0, fabs(t))) {
      memcpy(xout + iout * SYMRV_NX, x, sizeof x);
      ++iout;
      *nout_done = iout;
      continue;
    }
    if (steps >= max_steps) { status = 1; break; }
    double H_try = H;
    int last = 0;
    if (t + H_try >= t_next - 1e-12 * H_try) { H_try = t_next - t; last = 1; }
    int kmax = k_target + 2 < SYMRV_KMAX ? k_target + 2 : SYMRV_KMAX;
    int kmin = k_target - 1 > 1 ? k_target - 1 : 1;
    int conv;
    int kdone = symrv_gbs_step(&c, t, x, f0, H_try, kmin, kmax, rtol, atol, T, err, &conv);
    if (kdone < 0) { status = 3; break; }
    ++steps;
    /* step-size factors and work per unit step for the computed columns */
    double best_w = INFINITY, best_fac = 0.02;
    int best_k = k_target;
    for (int j = kmin; j < kdone; ++j) {
      double fac = isfinite(err[j]) ? 0.94 * pow(0.65 / fmax(err[j], 1e-300), 1.0 / (2 * j + 1))
                                    : 0.02;
      fac = fmin(4.0, fmax(0.02, fac));
      double work = (1.0 + (j + 1) * (j + 1)) / fac;
      if (work < best_w) { best_w = work; best_fac = fac; best_k = j; }
    }
    if (!conv) {
      ++rejected;
      H = H_try * fmin(0.5, best_fac);
      if (kdone == kmax && kmax < SYMRV_KMAX) k_target = kmax;
      if (H < 1e-14 * fmax(1.0, fabs(t))) { status = 2; break; }
      continue;
    }
    double* xn = T[kdone - 1];
    if (!symrv_finite(xn)) {
      ++rejected;
      H = 0.25 * H_try;
      if (H < 1e-14 * fmax(1.0, fabs(t))) { status = 2; break; }
      continue;
    }
    memcpy(x, xn, sizeof x);
    t = last ? t_next : t + H_try;
    if (symrv_f(&c, t, x, f0)) { status = 3; break; }
    double H_new = H_try * best_fac;
    if (best_k == kdone - 1 && best_k + 1 < SYMRV_KMAX) {
      /* the highest computed column was the cheapest: try one more next time */
      H_new *= (1.0 + (best_k + 2.0) * (best_k + 2.0)) / (1.0 + (best_k + 1.0) * (best_k + 1.0));
      best_k += 1;
    }
    k_target = best_k < 2 ? 2 : best_k;
    /* a step shortened to hit an output does not shrink the next one */
    H = last ? fmax(H_new, H) : H_new;
  }
done:
  info[0] = (double)steps;
  info[1] = (double)rejected;
  info[2] = (double)c.nfev;
  info[3] = t;
  info[4] = H;
  if (status != 0) {
    /* leave the state reached in the first unfilled row for the caller */
    if (*nout_done < nout) memcpy(xout + (*nout_done) * SYMRV_NX, x, sizeof x);
  }
  return status;
}

SYMRV_EXPORT int symrv_outputs(const double* x, const double* theta, const double* t,
                               long long n, double* y) {
  const casadi_real* arg[3];
  casadi_real* res[1];
  casadi_int iw[0 + 1];
  casadi_real w[21 + 1];
  for (long long i = 0; i < n; ++i) {
    arg[0] = x + i * 13;
    arg[1] = theta;
    arg[2] = t + i;
    res[0] = y + i * 27;
    if (symrv_out(arg, res, iw, w, 0)) return 1;
  }
  return 0;
}

/* The Python binding of tentou (module tentou._core): shared declarations.
 *
 * Each Python object owns or borrows one library object: a Model owns a tn_model or borrows
 * the one inside a Scenario (and keeps that Scenario alive); a State, Control or Damage keeps
 * its Model alive. Arrays are handed to numpy as views of the library's own memory (a View
 * exporting the buffer protocol and holding a reference to its owner), so nothing is copied
 * and the memory cannot go away under an array. Long runs release the GIL. Prefix tnp_. */
#ifndef TENTOU_PY_CORE_H
#define TENTOU_PY_CORE_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <tentou.h>

typedef struct tnp_model {
    PyObject_HEAD
    tn_model *m;     /* owned when owner is NULL, else inside owner */
    PyObject *owner; /* the Scenario the model belongs to, or NULL */
} tnp_model;

typedef struct tnp_scenario {
    PyObject_HEAD
    tn_scenario *sc; /* owned */
} tnp_scenario;

typedef struct tnp_state {
    PyObject_HEAD
    tn_state *s;      /* owned */
    tnp_model *model; /* strong reference */
} tnp_state;

typedef struct tnp_control {
    PyObject_HEAD
    tn_control c;
    tnp_model *model; /* strong reference */
} tnp_control;

typedef struct tnp_damage {
    PyObject_HEAD
    tn_damage *d;     /* owned */
    tnp_model *model; /* strong reference */
} tnp_damage;

extern PyTypeObject tnp_model_type, tnp_scenario_type, tnp_state_type, tnp_control_type,
    tnp_damage_type, tnp_view_type, tnp_batch_type;

/* Raises the tentou exception of err's status, carrying file, line, column and message;
 * returns NULL. */
PyObject *tnp_raise(const tn_error *err);
/* Raises tentou.Error of the given status with a plain message; returns NULL. */
PyObject *tnp_raise_msg(tn_status code, const char *message);
/* A view of n-dimensional C-contiguous memory owned by owner; fmt is 'd' (double), 'i' (int)
 * or 'B' (unsigned char). dims holds ndim (1 to 3) extents. */
PyObject *tnp_view(PyObject *owner, void *buf, char fmt, int readonly, int ndim,
                   const Py_ssize_t *dims);
/* Copies exactly n doubles from any buffer of doubles (or a sequence of numbers) into out;
 * sets a ValueError naming what and returns -1 on a wrong length or type. */
int tnp_doubles(PyObject *obj, double *out, Py_ssize_t n, const char *what);
/* A Model object borrowing m from owner (a Scenario). */
PyObject *tnp_model_borrow(tn_model *m, PyObject *owner);
/* Reads the inputs of one step into in: torques (nv, or None), pushes and point forces
 * (sequences of tuples, see State.step), control (a Control or None; borrowed, must stay
 * alive while in is used). Returns -1 with an exception set on bad input. */
int tnp_input_parse(const tn_model *m, PyObject *tau, PyObject *pushes, PyObject *forces,
                    PyObject *control, tn_input *in);
/* The damage report as the YAML text tn_damage_print_yaml writes, a str. */
PyObject *tnp_damage_yaml(const tn_damage *d, const tn_model *m);

/* module functions living in their own files */
PyObject *tnp_fall(PyObject *self, PyObject *args, PyObject *kw);
PyObject *tnp_evolve(PyObject *self, PyObject *args, PyObject *kw);
PyObject *tnp_sweep(PyObject *self, PyObject *args, PyObject *kw);
PyObject *tnp_fitness_control(PyObject *self, PyObject *args);
PyObject *tnp_fitness_genes(PyObject *self, PyObject *args);
PyObject *tnp_fitness_bounds(PyObject *self, PyObject *args);

#endif

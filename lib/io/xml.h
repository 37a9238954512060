/* A small XML layer over expat for the URDF and mesh readers (internal, tni_ prefix, never
 * installed). Only lib/io/xml.c includes expat.h (the build's layering check).
 *
 * tni_xml_load parses a file once into a tree of elements, each keeping its name, attributes
 * and the 1-based line and column of its start tag; text content is dropped (URDF keeps its
 * data in attributes). The file may be at most TNI_XML_MAX_BYTES long and hold at most
 * TNI_XML_MAX_ELEMENTS elements: bounded memory whatever the input.
 *
 * tni_xml_stream hands a file's start tags, end tags and text to callbacks as expat reads it,
 * keeping nothing: for files whose data is in their text (a mesh's vertex arrays), of any
 * length. */
#ifndef TENTOU_IO_XML_H
#define TENTOU_IO_XML_H

#include "tentou/base.h"

#define TNI_XML_MAX_BYTES (64L << 20)
#define TNI_XML_MAX_ELEMENTS 1000000

typedef struct tni_xel tni_xel;
struct tni_xel {
    const char *name;     /* tag name */
    const char **attr;    /* name, value, name, value, ..., NULL */
    int line, column;     /* of the start tag, 1-based */
    tni_xel *parent, *child, *next; /* first child, next sibling */
};

typedef struct tni_xfile {
    char path[256];
    tni_xel *root;
    void *arena;          /* every allocation of the tree, freed together */
} tni_xfile;

/* Parses path; on failure reports "file:line:col: error: ..." (TN_ERR_IO or TN_ERR_PARSE). */
tn_status tni_xml_load(tni_xfile *f, const char *path, tn_error *err);
void tni_xml_free(tni_xfile *f);
/* The value of attribute name of e, NULL when absent. */
const char *tni_xml_attr(const tni_xel *e, const char *name);
/* The first child of e named name, NULL when none; tni_xml_next finds the next such sibling. */
tni_xel *tni_xml_child(const tni_xel *e, const char *name);
tni_xel *tni_xml_next(const tni_xel *e);
/* Records an error at e's start tag; returns TN_ERR_SCHEMA. */
tn_status tni_xml_error(const tni_xfile *f, const tni_xel *e, tn_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* ---- streaming ---- */

typedef struct tni_xstream tni_xstream; /* a parse under way */
typedef struct tni_xcallbacks {
    void (*start)(tni_xstream *s, void *user, const char *name, const char **attr);
    void (*end)(tni_xstream *s, void *user, const char *name);
    /* a piece of an element's text: one text may arrive in several pieces, cut anywhere */
    void (*text)(tni_xstream *s, void *user, const char *text, int len);
} tni_xcallbacks;

/* Streams path through the callbacks (any may be NULL). Fails with "file:line:col: error:
 * ..." on malformed XML (TN_ERR_PARSE), an unreadable file (TN_ERR_IO), or the first
 * tni_xml_stream_fail of a callback. */
tn_status tni_xml_stream(const char *path, const tni_xcallbacks *cb, void *user, tn_error *err);
/* From a callback: where expat is, 1-based: the start of the tag, or of the piece of text,
 * being handed over. */
void tni_xml_stream_where(const tni_xstream *s, int *line, int *column);
/* From a callback: stops the parse with an error at line:column (line 0: where expat is);
 * later calls keep the first error, and no callback runs after it. */
void tni_xml_stream_fail(tni_xstream *s, int line, int column, tn_status code, const char *fmt,
                         ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

#endif

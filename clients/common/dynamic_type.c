/*
 * dynamic_type.c — XTypes complete TypeObjects -> a type tree with the C in-memory layout
 * -> JSON for samples.
 *
 * Layout rules (those of Cyclone's type builder, i.e. the idlc C mapping):
 *   boolean, octet, int8, uint8, char 1; int16, uint16, wchar 2; int32, uint32, float,
 *   enum 4; int64, uint64, double 8 (natural alignment); bitmask 1/2/4/8 by bit_bound;
 *   string, wstring: a pointer; string<N>: char[N+1]; sequence: dds_sequence_t
 *   {_maximum, _length, _buffer, _release}; T a[N][M]: N*M T's; struct: members in
 *   declaration order at their natural alignment, a base struct first as a nested struct,
 *   size rounded up to the struct's alignment; union: {discriminator; union {...} _u},
 *   _u at the largest member alignment; @optional and @external members are pointers,
 *   except that an optional/external string is the string pointer itself (NULL =
 *   absent). The reader module checks the resulting size and alignment against the
 *   descriptor the type builder made, so a mismatch is reported instead of misread.
 */
#include "dynamic_type.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

#include <dds/ddsi/ddsi_xt_typeinfo.h>

/* Not in 0.10.2's generated XTypes header; values from the XTypes 1.3 specification. */
#ifndef DDS_XTypes_TK_INT8
#define DDS_XTypes_TK_INT8 0x0C
#endif
#ifndef DDS_XTypes_TK_UINT8
#define DDS_XTypes_TK_UINT8 0x0D
#endif

#define MAX_NESTING 64

typedef enum dyn_kind {
  DYN_BOOLEAN,
  DYN_BYTE,
  DYN_INT8,
  DYN_UINT8,
  DYN_CHAR8,
  DYN_INT16,
  DYN_UINT16,
  DYN_CHAR16,
  DYN_INT32,
  DYN_UINT32,
  DYN_INT64,
  DYN_UINT64,
  DYN_FLOAT32,
  DYN_FLOAT64,
  DYN_STRING,   /* bound 0: char *; else char[bound + 1] */
  DYN_WSTRING,  /* bound 0: wchar_t *; else wchar_t[bound + 1] */
  DYN_ENUM,
  DYN_BITMASK,
  DYN_SEQUENCE,
  DYN_ARRAY,
  DYN_ALIAS,
  DYN_STRUCT,
  DYN_UNION
} dyn_kind;

typedef struct dyn_node dyn_node;

typedef struct dyn_member {
  char *name;
  uint32_t offset;
  bool is_key;
  bool is_optional;
  bool is_external;
  dyn_node *type;
} dyn_member;

typedef struct dyn_literal {
  int64_t value; /* enum: the literal's value; bitmask: the flag's bit position */
  char *name;
} dyn_literal;

typedef struct dyn_case {
  char *name;
  dyn_node *type;
  bool is_external;
  bool is_default;
  uint32_t n_labels;
  int32_t *labels;
} dyn_case;

typedef enum layout_state { LAYOUT_TODO, LAYOUT_BUSY, LAYOUT_DONE } layout_state;

struct dyn_node {
  dyn_kind kind;
  layout_state layout;
  uint32_t size;
  uint32_t align;
  char *name;                     /* struct, union, enum, bitmask, alias: qualified name */
  bool has_hash;                  /* reached through a complete type identifier */
  DDS_XTypes_EquivalenceHash hash;
  uint32_t bound;                 /* strings, sequences: 0 = unbounded */
  dyn_node *element;              /* sequence, array element; alias: the aliased type */
  uint32_t n_dims;                /* array */
  uint32_t *dims;
  uint32_t count;                 /* array: product of dims */
  dyn_node *base;                 /* struct: base struct or NULL */
  uint16_t extensibility;         /* struct, union: DDS_XTypes_IS_FINAL/APPENDABLE/MUTABLE */
  bool has_key_members;           /* struct */
  uint32_t n_members;             /* struct */
  dyn_member *members;
  uint16_t bit_bound;             /* enum, bitmask */
  uint32_t n_literals;            /* enum literals, bitmask flags */
  dyn_literal *literals;
  dyn_node *discriminator;        /* union */
  uint32_t member_offset;         /* union: offset of the _u part */
  uint32_t n_cases;
  dyn_case *cases;
};

struct shipsim_dynamic_type {
  dyn_node *root;
  dyn_node **nodes; /* every node, owned here */
  size_t n_nodes;
  size_t nodes_capacity;
};

/* ---- building ---------------------------------------------------------------------- */

typedef struct builder {
  shipsim_dynamic_type *type;
  dds_entity_t entity;
  dds_duration_t timeout;
  char *error;
  size_t error_size;
  bool failed;
  int depth;
  char path[512]; /* member path being built, for messages */
} builder;

static void build_fail(builder *b, const char *format, ...)
{
  if (b->failed)
    return;
  b->failed = true;
  if (b->error == NULL || b->error_size == 0)
    return;
  char what[400];
  va_list ap;
  va_start(ap, format);
  vsnprintf(what, sizeof what, format, ap);
  va_end(ap);
  if (b->path[0] != '\0')
    snprintf(b->error, b->error_size, "member '%s': %s", b->path, what);
  else
    snprintf(b->error, b->error_size, "%s", what);
}

static char *copy_string(builder *b, const char *s)
{
  char *c = strdup(s != NULL ? s : "");
  if (c == NULL)
    build_fail(b, "out of memory");
  return c;
}

static dyn_node *new_node(builder *b, dyn_kind kind)
{
  shipsim_dynamic_type *t = b->type;
  if (t->n_nodes == t->nodes_capacity) {
    size_t capacity = t->nodes_capacity == 0 ? 32 : 2 * t->nodes_capacity;
    dyn_node **nodes = realloc(t->nodes, capacity * sizeof *nodes);
    if (nodes == NULL) {
      build_fail(b, "out of memory");
      return NULL;
    }
    t->nodes = nodes;
    t->nodes_capacity = capacity;
  }
  dyn_node *n = calloc(1, sizeof *n);
  if (n == NULL) {
    build_fail(b, "out of memory");
    return NULL;
  }
  n->kind = kind;
  t->nodes[t->n_nodes++] = n;
  return n;
}

static dyn_node *find_hashed(const builder *b, const DDS_XTypes_EquivalenceHash hash)
{
  for (size_t i = 0; i < b->type->n_nodes; i++) {
    dyn_node *n = b->type->nodes[i];
    if (n->has_hash && memcmp(n->hash, hash, sizeof n->hash) == 0)
      return n;
  }
  return NULL;
}

/* Remember where we are for error messages; returns the previous path length. */
static size_t path_push(builder *b, const char *name, bool as_index)
{
  size_t len = strlen(b->path);
  if (as_index)
    snprintf(b->path + len, sizeof b->path - len, "[]");
  else
    snprintf(b->path + len, sizeof b->path - len, "%s%s", len > 0 ? "." : "", name);
  return len;
}

static void path_pop(builder *b, size_t len)
{
  b->path[len] = '\0';
}

static dyn_node *build_from_id(builder *b, const DDS_XTypes_TypeIdentifier *id);

static const char *type_kind_name(uint8_t kind)
{
  switch (kind) {
  case DDS_XTypes_TK_FLOAT128: return "long double (float128)";
  case DDS_XTypes_TK_MAP: return "map";
  case DDS_XTypes_TK_BITSET: return "bitset";
  case DDS_XTypes_TK_ANNOTATION: return "annotation";
  case DDS_XTypes_TI_PLAIN_MAP_SMALL:
  case DDS_XTypes_TI_PLAIN_MAP_LARGE: return "map";
  case DDS_XTypes_TI_STRONGLY_CONNECTED_COMPONENT: return "strongly connected component";
  case DDS_XTypes_EK_MINIMAL: return "minimal type reference (no member names)";
  default: return "unknown";
  }
}

static dyn_node *primitive_node(builder *b, dyn_kind kind)
{
  /* one node per primitive kind and type */
  for (size_t i = 0; i < b->type->n_nodes; i++) {
    dyn_node *n = b->type->nodes[i];
    if (n->kind == kind && kind <= DYN_FLOAT64)
      return n;
  }
  return new_node(b, kind);
}

static bool primitive_kind(uint8_t xtypes_kind, dyn_kind *kind)
{
  switch (xtypes_kind) {
  case DDS_XTypes_TK_BOOLEAN: *kind = DYN_BOOLEAN; return true;
  case DDS_XTypes_TK_BYTE: *kind = DYN_BYTE; return true;
  case DDS_XTypes_TK_INT8: *kind = DYN_INT8; return true;
  case DDS_XTypes_TK_UINT8: *kind = DYN_UINT8; return true;
  case DDS_XTypes_TK_CHAR8: *kind = DYN_CHAR8; return true;
  case DDS_XTypes_TK_INT16: *kind = DYN_INT16; return true;
  case DDS_XTypes_TK_UINT16: *kind = DYN_UINT16; return true;
  case DDS_XTypes_TK_CHAR16: *kind = DYN_CHAR16; return true;
  case DDS_XTypes_TK_INT32: *kind = DYN_INT32; return true;
  case DDS_XTypes_TK_UINT32: *kind = DYN_UINT32; return true;
  case DDS_XTypes_TK_INT64: *kind = DYN_INT64; return true;
  case DDS_XTypes_TK_UINT64: *kind = DYN_UINT64; return true;
  case DDS_XTypes_TK_FLOAT32: *kind = DYN_FLOAT32; return true;
  case DDS_XTypes_TK_FLOAT64: *kind = DYN_FLOAT64; return true;
  default: return false;
  }
}

static dyn_node *collection_node(builder *b, dyn_kind kind, uint32_t bound,
                                 const DDS_XTypes_TypeIdentifier *element_id)
{
  dyn_node *n = new_node(b, kind);
  if (n == NULL)
    return NULL;
  n->bound = bound;
  size_t len = path_push(b, "", true);
  n->element = build_from_id(b, element_id);
  path_pop(b, len);
  return n->element != NULL ? n : NULL;
}

static dyn_node *array_node(builder *b, uint32_t n_dims, const uint32_t *dims,
                            const DDS_XTypes_TypeIdentifier *element_id)
{
  if (n_dims == 0) {
    build_fail(b, "array without dimensions");
    return NULL;
  }
  dyn_node *n = new_node(b, DYN_ARRAY);
  if (n == NULL)
    return NULL;
  n->dims = calloc(n_dims, sizeof *n->dims);
  if (n->dims == NULL) {
    build_fail(b, "out of memory");
    return NULL;
  }
  n->n_dims = n_dims;
  uint64_t count = 1;
  for (uint32_t i = 0; i < n_dims; i++) {
    n->dims[i] = dims[i];
    count *= dims[i];
    if (dims[i] == 0 || count > UINT32_MAX) {
      build_fail(b, "array dimension %u is 0 or the array is too large", (unsigned)i);
      return NULL;
    }
  }
  n->count = (uint32_t)count;
  size_t len = path_push(b, "", true);
  n->element = build_from_id(b, element_id);
  path_pop(b, len);
  return n->element != NULL ? n : NULL;
}

/* The extensibility a struct's or a union's flags give it. */
static uint16_t extensibility_of(DDS_XTypes_TypeFlag flags)
{
  return (flags & DDS_XTypes_IS_MUTABLE)      ? DDS_XTypes_IS_MUTABLE
         : (flags & DDS_XTypes_IS_APPENDABLE) ? DDS_XTypes_IS_APPENDABLE
                                              : DDS_XTypes_IS_FINAL;
}

/*
 * Zeroed room for the `count` entries (of `size` bytes) of a type's member, case, literal or
 * flag list: at least one, so that an empty list is not NULL. NULL after build_fail: the
 * list's buffer is missing ("KIND NAME: LIST missing") or memory ran out.
 */
static void *build_list(builder *b, uint32_t count, const void *buffer, size_t size,
                        const char *kind, const char *name, const char *list)
{
  if (count > 0 && buffer == NULL) {
    build_fail(b, "%s %s: %s missing", kind, name, list);
    return NULL;
  }
  void *room = calloc(count > 0 ? count : 1, size);
  if (room == NULL)
    build_fail(b, "out of memory");
  return room;
}

static bool build_struct(builder *b, dyn_node *n, const DDS_XTypes_CompleteStructType *st)
{
  n->kind = DYN_STRUCT;
  if ((n->name = copy_string(b, st->header.detail.type_name)) == NULL)
    return false;
  n->extensibility = extensibility_of(st->struct_flags);
  if (st->header.base_type._d != DDS_XTypes_TK_NONE) {
    n->base = build_from_id(b, &st->header.base_type);
    if (n->base == NULL)
      return false;
    while (n->base->kind == DYN_ALIAS)
      n->base = n->base->element;
    if (n->base->kind != DYN_STRUCT) {
      build_fail(b, "base type of %s is not a struct", n->name);
      return false;
    }
  }
  uint32_t count = st->member_seq._length;
  n->members = build_list(b, count, st->member_seq._buffer, sizeof *n->members, "struct",
                          n->name, "member list");
  if (n->members == NULL)
    return false;
  n->n_members = count;
  for (uint32_t i = 0; i < count; i++) {
    const DDS_XTypes_CompleteStructMember *m = &st->member_seq._buffer[i];
    dyn_member *dm = &n->members[i];
    if ((dm->name = copy_string(b, m->detail.name)) == NULL)
      return false;
    dm->is_key = (m->common.member_flags & DDS_XTypes_IS_KEY) != 0;
    dm->is_optional = (m->common.member_flags & DDS_XTypes_IS_OPTIONAL) != 0;
    dm->is_external = (m->common.member_flags & DDS_XTypes_IS_EXTERNAL) != 0;
    if (dm->is_key)
      n->has_key_members = true;
    size_t len = path_push(b, dm->name, false);
    dm->type = build_from_id(b, &m->common.member_type_id);
    path_pop(b, len);
    if (dm->type == NULL)
      return false;
  }
  return true;
}

static bool build_union(builder *b, dyn_node *n, const DDS_XTypes_CompleteUnionType *ut)
{
  n->kind = DYN_UNION;
  if ((n->name = copy_string(b, ut->header.detail.type_name)) == NULL)
    return false;
  n->extensibility = extensibility_of(ut->union_flags);
  size_t len = path_push(b, "discriminator", false);
  n->discriminator = build_from_id(b, &ut->discriminator.common.type_id);
  path_pop(b, len);
  if (n->discriminator == NULL)
    return false;
  const dyn_node *d = n->discriminator;
  while (d->kind == DYN_ALIAS)
    d = d->element;
  switch (d->kind) {
  case DYN_BOOLEAN: case DYN_BYTE: case DYN_INT8: case DYN_UINT8: case DYN_CHAR8:
  case DYN_INT16: case DYN_UINT16: case DYN_CHAR16: case DYN_INT32: case DYN_UINT32:
  case DYN_INT64: case DYN_UINT64: case DYN_ENUM:
    break;
  default:
    build_fail(b, "union %s: unsupported discriminator type", n->name);
    return false;
  }
  uint32_t count = ut->member_seq._length;
  n->cases = build_list(b, count, ut->member_seq._buffer, sizeof *n->cases, "union", n->name,
                        "member list");
  if (n->cases == NULL)
    return false;
  n->n_cases = count;
  for (uint32_t i = 0; i < count; i++) {
    const DDS_XTypes_CompleteUnionMember *m = &ut->member_seq._buffer[i];
    dyn_case *c = &n->cases[i];
    if ((c->name = copy_string(b, m->detail.name)) == NULL)
      return false;
    c->is_external = (m->common.member_flags & DDS_XTypes_IS_EXTERNAL) != 0;
    c->is_default = (m->common.member_flags & DDS_XTypes_IS_DEFAULT) != 0;
    uint32_t n_labels = m->common.label_seq._length;
    if (n_labels > 0) {
      if (m->common.label_seq._buffer == NULL) {
        build_fail(b, "union %s: labels of %s missing", n->name, c->name);
        return false;
      }
      c->labels = calloc(n_labels, sizeof *c->labels);
      if (c->labels == NULL) {
        build_fail(b, "out of memory");
        return false;
      }
      memcpy(c->labels, m->common.label_seq._buffer, n_labels * sizeof *c->labels);
      c->n_labels = n_labels;
    }
    len = path_push(b, c->name, false);
    c->type = build_from_id(b, &m->common.type_id);
    path_pop(b, len);
    if (c->type == NULL)
      return false;
  }
  return true;
}

static bool build_enum(builder *b, dyn_node *n, const DDS_XTypes_CompleteEnumeratedType *et)
{
  n->kind = DYN_ENUM;
  if ((n->name = copy_string(b, et->header.detail.type_name)) == NULL)
    return false;
  n->bit_bound = et->header.common.bit_bound;
  uint32_t count = et->literal_seq._length;
  n->literals = build_list(b, count, et->literal_seq._buffer, sizeof *n->literals, "enum",
                           n->name, "literal list");
  if (n->literals == NULL)
    return false;
  n->n_literals = count;
  for (uint32_t i = 0; i < count; i++) {
    n->literals[i].value = et->literal_seq._buffer[i].common.value;
    if ((n->literals[i].name = copy_string(b, et->literal_seq._buffer[i].detail.name)) == NULL)
      return false;
  }
  return true;
}

static bool build_bitmask(builder *b, dyn_node *n, const DDS_XTypes_CompleteBitmaskType *bt)
{
  n->kind = DYN_BITMASK;
  if ((n->name = copy_string(b, bt->header.detail.type_name)) == NULL)
    return false;
  n->bit_bound = bt->header.common.bit_bound;
  if (n->bit_bound == 0 || n->bit_bound > 64) {
    build_fail(b, "bitmask %s: bit bound %u", n->name, (unsigned)n->bit_bound);
    return false;
  }
  uint32_t count = bt->flag_seq._length;
  n->literals = build_list(b, count, bt->flag_seq._buffer, sizeof *n->literals, "bitmask",
                           n->name, "flag list");
  if (n->literals == NULL)
    return false;
  n->n_literals = count;
  for (uint32_t i = 0; i < count; i++) {
    n->literals[i].value = bt->flag_seq._buffer[i].common.position;
    if ((n->literals[i].name = copy_string(b, bt->flag_seq._buffer[i].detail.name)) == NULL)
      return false;
  }
  return true;
}

/* Fill node n from a complete type object. */
static bool build_from_object(builder *b, dyn_node *n, const DDS_XTypes_CompleteTypeObject *to)
{
  switch (to->_d) {
  case DDS_XTypes_TK_ALIAS:
    n->kind = DYN_ALIAS;
    if ((n->name = copy_string(b, to->_u.alias_type.header.detail.type_name)) == NULL)
      return false;
    n->element = build_from_id(b, &to->_u.alias_type.body.common.related_type);
    return n->element != NULL;
  case DDS_XTypes_TK_STRUCTURE:
    return build_struct(b, n, &to->_u.struct_type);
  case DDS_XTypes_TK_UNION:
    return build_union(b, n, &to->_u.union_type);
  case DDS_XTypes_TK_ENUM:
    return build_enum(b, n, &to->_u.enumerated_type);
  case DDS_XTypes_TK_BITMASK:
    return build_bitmask(b, n, &to->_u.bitmask_type);
  case DDS_XTypes_TK_SEQUENCE: {
    n->kind = DYN_SEQUENCE;
    n->bound = to->_u.sequence_type.header.common.bound;
    size_t len = path_push(b, "", true);
    n->element = build_from_id(b, &to->_u.sequence_type.element.common.type);
    path_pop(b, len);
    return n->element != NULL;
  }
  case DDS_XTypes_TK_ARRAY: {
    const DDS_XTypes_LBoundSeq *bounds = &to->_u.array_type.header.common.bound_seq;
    if (bounds->_length == 0 || bounds->_buffer == NULL) {
      build_fail(b, "array without dimensions");
      return false;
    }
    dyn_node *a = array_node(b, bounds->_length, bounds->_buffer,
                             &to->_u.array_type.element.common.type);
    if (a == NULL)
      return false;
    /* n stands for the array: make it an alias of the plain array node */
    n->kind = DYN_ALIAS;
    n->element = a;
    return true;
  }
  default:
    build_fail(b, "type kind %s is not supported", type_kind_name(to->_d));
    return false;
  }
}

static dyn_node *build_from_hash(builder *b, const DDS_XTypes_TypeIdentifier *id)
{
  dyn_node *n = find_hashed(b, id->_u.equivalence_hash);
  if (n != NULL)
    return n;
  dds_typeobj_t *object = NULL;
  dds_return_t rc = dds_get_typeobj(b->entity, (const dds_typeid_t *)(const void *)id,
                                    b->timeout, &object);
  if (rc != DDS_RETCODE_OK || object == NULL) {
    build_fail(b, "type object not available (%s)", dds_strretcode(rc));
    return NULL;
  }
  const DDS_XTypes_TypeObject *xobject = (const DDS_XTypes_TypeObject *)(const void *)object;
  if (xobject->_d != DDS_XTypes_EK_COMPLETE) {
    build_fail(b, "peer gave a minimal type object only (no member names)");
    dds_free_typeobj(object);
    return NULL;
  }
  /* registered before its contents are built, so a recursive reference finds it */
  if ((n = new_node(b, DYN_STRUCT)) == NULL) {
    dds_free_typeobj(object);
    return NULL;
  }
  n->has_hash = true;
  memcpy(n->hash, id->_u.equivalence_hash, sizeof n->hash);
  bool ok = build_from_object(b, n, &xobject->_u.complete);
  dds_free_typeobj(object);
  return ok ? n : NULL;
}

static dyn_node *build_from_id(builder *b, const DDS_XTypes_TypeIdentifier *id)
{
  if (b->failed)
    return NULL;
  if (id == NULL) {
    build_fail(b, "missing type identifier");
    return NULL;
  }
  if (++b->depth > MAX_NESTING) {
    build_fail(b, "type nests deeper than %d levels", MAX_NESTING);
    b->depth--;
    return NULL;
  }
  dyn_node *n = NULL;
  dyn_kind kind;
  if (primitive_kind(id->_d, &kind)) {
    n = primitive_node(b, kind);
  } else {
    switch (id->_d) {
    case DDS_XTypes_TI_STRING8_SMALL:
    case DDS_XTypes_TI_STRING16_SMALL:
      if ((n = new_node(b, id->_d == DDS_XTypes_TI_STRING8_SMALL ? DYN_STRING : DYN_WSTRING)))
        n->bound = id->_u.string_sdefn.bound;
      break;
    case DDS_XTypes_TI_STRING8_LARGE:
    case DDS_XTypes_TI_STRING16_LARGE:
      if ((n = new_node(b, id->_d == DDS_XTypes_TI_STRING8_LARGE ? DYN_STRING : DYN_WSTRING)))
        n->bound = id->_u.string_ldefn.bound;
      break;
    case DDS_XTypes_TI_PLAIN_SEQUENCE_SMALL:
      n = collection_node(b, DYN_SEQUENCE, id->_u.seq_sdefn.bound,
                          id->_u.seq_sdefn.element_identifier);
      break;
    case DDS_XTypes_TI_PLAIN_SEQUENCE_LARGE:
      n = collection_node(b, DYN_SEQUENCE, id->_u.seq_ldefn.bound,
                          id->_u.seq_ldefn.element_identifier);
      break;
    case DDS_XTypes_TI_PLAIN_ARRAY_SMALL: {
      const DDS_XTypes_SBoundSeq *s = &id->_u.array_sdefn.array_bound_seq;
      uint32_t dims[32];
      if (s->_length == 0 || s->_length > 32 || s->_buffer == NULL) {
        build_fail(b, "array with %u dimensions", (unsigned)s->_length);
        break;
      }
      for (uint32_t i = 0; i < s->_length; i++)
        dims[i] = s->_buffer[i];
      n = array_node(b, s->_length, dims, id->_u.array_sdefn.element_identifier);
      break;
    }
    case DDS_XTypes_TI_PLAIN_ARRAY_LARGE: {
      const DDS_XTypes_LBoundSeq *s = &id->_u.array_ldefn.array_bound_seq;
      if (s->_length == 0 || s->_buffer == NULL) {
        build_fail(b, "array without dimensions");
        break;
      }
      n = array_node(b, s->_length, s->_buffer, id->_u.array_ldefn.element_identifier);
      break;
    }
    case DDS_XTypes_EK_COMPLETE:
      n = build_from_hash(b, id);
      break;
    default:
      build_fail(b, "type kind %s is not supported", type_kind_name(id->_d));
      break;
    }
  }
  b->depth--;
  return b->failed ? NULL : n;
}

/* ---- layout ------------------------------------------------------------------------- */

static uint32_t align_up(uint32_t offset, uint32_t align)
{
  return align <= 1 ? offset : (offset + align - 1) / align * align;
}

static bool compute_layout(builder *b, dyn_node *n);

/* The element of a sequence or of a pointer member is laid out later if it is busy now
 * (a recursive type through a sequence or an @external member is fine). */
static bool layout_indirect(builder *b, dyn_node *n)
{
  return n->layout == LAYOUT_BUSY || compute_layout(b, n);
}

static bool layout_member(builder *b, dyn_node *t, bool is_pointer, uint32_t *size,
                          uint32_t *align)
{
  if (is_pointer) {
    *size = (uint32_t)sizeof(void *);
    *align = (uint32_t)_Alignof(void *);
    return layout_indirect(b, t);
  }
  if (t->layout == LAYOUT_BUSY) {
    build_fail(b, "type %s contains itself", t->name != NULL ? t->name : "?");
    return false;
  }
  if (!compute_layout(b, t))
    return false;
  *size = t->size;
  *align = t->align;
  return true;
}

static bool compute_layout(builder *b, dyn_node *n)
{
  if (n->layout == LAYOUT_DONE)
    return true;
  n->layout = LAYOUT_BUSY;
  uint32_t size = 0, align = 1;
  switch (n->kind) {
  case DYN_BOOLEAN: case DYN_BYTE: case DYN_INT8: case DYN_UINT8: case DYN_CHAR8:
    size = align = 1;
    break;
  case DYN_INT16: case DYN_UINT16: case DYN_CHAR16:
    size = align = 2;
    break;
  case DYN_INT32: case DYN_UINT32: case DYN_ENUM:
    size = align = 4;
    break;
  case DYN_FLOAT32:
    size = 4;
    align = (uint32_t)_Alignof(float);
    break;
  case DYN_INT64: case DYN_UINT64:
    size = 8;
    align = (uint32_t)_Alignof(int64_t);
    break;
  case DYN_FLOAT64:
    size = 8;
    align = (uint32_t)_Alignof(double);
    break;
  case DYN_STRING:
    if (n->bound == 0) {
      size = (uint32_t)sizeof(char *);
      align = (uint32_t)_Alignof(char *);
    } else {
      size = n->bound + 1;
      align = 1;
    }
    break;
  case DYN_WSTRING:
    if (n->bound == 0) {
      size = (uint32_t)sizeof(wchar_t *);
      align = (uint32_t)_Alignof(wchar_t *);
    } else {
      size = (n->bound + 1) * (uint32_t)sizeof(wchar_t);
      align = (uint32_t)_Alignof(wchar_t);
    }
    break;
  case DYN_BITMASK:
    size = n->bit_bound > 32 ? 8 : n->bit_bound > 16 ? 4 : n->bit_bound > 8 ? 2 : 1;
    align = size == 8 ? (uint32_t)_Alignof(uint64_t) : size;
    break;
  case DYN_SEQUENCE:
    size = (uint32_t)sizeof(dds_sequence_t);
    align = (uint32_t)_Alignof(dds_sequence_t);
    if (!layout_indirect(b, n->element))
      return false;
    break;
  case DYN_ARRAY: {
    uint32_t element_size, element_align;
    if (!layout_member(b, n->element, false, &element_size, &element_align))
      return false;
    if (element_size != 0 && n->count > UINT32_MAX / element_size) {
      build_fail(b, "array too large");
      return false;
    }
    size = n->count * element_size;
    align = element_align;
    break;
  }
  case DYN_ALIAS:
    if (!layout_member(b, n->element, false, &size, &align))
      return false;
    break;
  case DYN_STRUCT: {
    uint32_t offset = 0;
    if (n->base != NULL) {
      if (!layout_member(b, n->base, false, &offset, &align))
        return false;
    }
    for (uint32_t i = 0; i < n->n_members; i++) {
      dyn_member *m = &n->members[i];
      uint32_t member_size, member_align;
      if (!layout_member(b, m->type, m->is_optional || m->is_external, &member_size,
                         &member_align))
        return false;
      if (member_align > align)
        align = member_align;
      offset = align_up(offset, member_align);
      m->offset = offset;
      if (member_size > UINT32_MAX - offset) {
        build_fail(b, "struct %s too large", n->name);
        return false;
      }
      offset += member_size;
    }
    size = align_up(offset, align);
    break;
  }
  case DYN_UNION: {
    uint32_t disc_size, disc_align, member_size = 0, member_align = 1;
    if (!layout_member(b, n->discriminator, false, &disc_size, &disc_align))
      return false;
    for (uint32_t i = 0; i < n->n_cases; i++) {
      uint32_t s, a;
      if (!layout_member(b, n->cases[i].type, n->cases[i].is_external, &s, &a))
        return false;
      if (s > member_size)
        member_size = s;
      if (a > member_align)
        member_align = a;
    }
    n->member_offset = align_up(disc_size, member_align);
    align = member_align > disc_align ? member_align : disc_align;
    size = align_up(n->member_offset + member_size, align);
    break;
  }
  }
  n->size = size;
  n->align = align;
  n->layout = LAYOUT_DONE;
  return true;
}

/* ---- public: create / destroy / accessors ------------------------------------------ */

void shipsim_dynamic_type_destroy(shipsim_dynamic_type **type)
{
  if (type == NULL || *type == NULL)
    return;
  shipsim_dynamic_type *t = *type;
  for (size_t i = 0; i < t->n_nodes; i++) {
    dyn_node *n = t->nodes[i];
    free(n->name);
    free(n->dims);
    for (uint32_t k = 0; n->members != NULL && k < n->n_members; k++)
      free(n->members[k].name);
    free(n->members);
    for (uint32_t k = 0; n->literals != NULL && k < n->n_literals; k++)
      free(n->literals[k].name);
    free(n->literals);
    for (uint32_t k = 0; n->cases != NULL && k < n->n_cases; k++) {
      free(n->cases[k].name);
      free(n->cases[k].labels);
    }
    free(n->cases);
    free(n);
  }
  free(t->nodes);
  free(t);
  *type = NULL;
}

shipsim_dynamic_type *shipsim_dynamic_type_create(dds_entity_t entity,
                                                  const dds_typeinfo_t *type_info,
                                                  double timeout_s, char *error,
                                                  size_t error_size)
{
  if (error != NULL && error_size > 0)
    error[0] = '\0';
  builder b;
  memset(&b, 0, sizeof b);
  b.entity = entity;
  b.timeout = timeout_s <= 0.0 ? 0 : (dds_duration_t)(timeout_s * 1e9);
  b.error = error;
  b.error_size = error_size;
  if (type_info == NULL) {
    build_fail(&b, "the peer announced no type information (not an XTypes peer?)");
    return NULL;
  }
  /* dds_typeinfo_t is struct ddsi_typeinfo { DDS_XTypes_TypeInformation x; } */
  const DDS_XTypes_TypeInformation *info =
      (const DDS_XTypes_TypeInformation *)(const void *)type_info;
  const DDS_XTypes_TypeIdentifier *id = &info->complete.typeid_with_size.type_id;
  if (id->_d != DDS_XTypes_EK_COMPLETE) {
    build_fail(&b, "the peer announced no complete type (member names unknown)");
    return NULL;
  }
  if ((b.type = calloc(1, sizeof *b.type)) == NULL) {
    build_fail(&b, "out of memory");
    return NULL;
  }
  dyn_node *root = build_from_id(&b, id);
  while (root != NULL && root->kind == DYN_ALIAS)
    root = root->element;
  if (root != NULL && root->kind != DYN_STRUCT && root->kind != DYN_UNION)
    build_fail(&b, "top-level type is not a struct or union");
  for (size_t i = 0; root != NULL && !b.failed && i < b.type->n_nodes; i++)
    compute_layout(&b, b.type->nodes[i]);
  if (b.failed || root == NULL) {
    if (!b.failed)
      build_fail(&b, "type could not be built");
    shipsim_dynamic_type_destroy(&b.type);
    return NULL;
  }
  b.type->root = root;
  return b.type;
}

const char *shipsim_dynamic_type_name(const shipsim_dynamic_type *type)
{
  return type->root->name;
}

size_t shipsim_dynamic_type_size(const shipsim_dynamic_type *type)
{
  return type->root->size;
}

size_t shipsim_dynamic_type_align(const shipsim_dynamic_type *type)
{
  return type->root->align;
}

/* ---- sample -> JSON ----------------------------------------------------------------- */

typedef struct converter {
  char *problem;
  size_t problem_size;
  bool have_problem;
  bool out_of_memory;
  int depth;
  char path[512];
} converter;

static void conv_problem(converter *c, const char *format, ...)
{
  if (c->have_problem)
    return;
  c->have_problem = true;
  if (c->problem == NULL || c->problem_size == 0)
    return;
  char what[400];
  va_list ap;
  va_start(ap, format);
  vsnprintf(what, sizeof what, format, ap);
  va_end(ap);
  snprintf(c->problem, c->problem_size, "%s: %s", c->path[0] != '\0' ? c->path : "sample",
           what);
}

static size_t conv_path_push_name(converter *c, const char *name)
{
  size_t len = strlen(c->path);
  snprintf(c->path + len, sizeof c->path - len, "%s%s", len > 0 ? "." : "", name);
  return len;
}

static size_t conv_path_push_index(converter *c, uint32_t index)
{
  size_t len = strlen(c->path);
  snprintf(c->path + len, sizeof c->path - len, "[%u]", (unsigned)index);
  return len;
}

/* Length of a valid UTF-8 sequence at s (of at most n bytes), 0 if invalid. */
static size_t utf8_sequence_length(const unsigned char *s, size_t n)
{
  unsigned char c = s[0];
  if (c < 0x80)
    return 1;
  size_t len;
  uint32_t cp;
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
    cp = c & 0x1Fu;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    cp = c & 0x0Fu;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (len > n)
    return 0;
  for (size_t i = 1; i < len; i++) {
    if ((s[i] & 0xC0) != 0x80)
      return 0;
    cp = (cp << 6) | (s[i] & 0x3Fu);
  }
  if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
      (cp >= 0xD800 && cp <= 0xDFFF))
    return 0;
  return len;
}

static void utf8_encode(uint32_t cp, char *out, size_t *len)
{
  if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
    cp = 0xFFFD;
  if (cp < 0x80) {
    out[0] = (char)cp;
    *len = 1;
  } else if (cp < 0x800) {
    out[0] = (char)(0xC0 | (cp >> 6));
    out[1] = (char)(0x80 | (cp & 0x3F));
    *len = 2;
  } else if (cp < 0x10000) {
    out[0] = (char)(0xE0 | (cp >> 12));
    out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
    out[2] = (char)(0x80 | (cp & 0x3F));
    *len = 3;
  } else {
    out[0] = (char)(0xF0 | (cp >> 18));
    out[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    out[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
    out[3] = (char)(0x80 | (cp & 0x3F));
    *len = 4;
  }
}

/* A JSON string from n bytes; invalid UTF-8 is replaced by U+FFFD (and reported). */
static json_t *conv_bytes(converter *c, const char *s, size_t n)
{
  const unsigned char *u = (const unsigned char *)s;
  size_t i = 0;
  while (i < n) {
    size_t l = utf8_sequence_length(u + i, n - i);
    if (l == 0)
      break;
    i += l;
  }
  if (i == n)
    return json_stringn(s, n);
  conv_problem(c, "string is not valid UTF-8 (bad bytes shown as U+FFFD)");
  char *clean = malloc(3 * n + 1);
  if (clean == NULL)
    return NULL;
  size_t out = 0;
  for (i = 0; i < n;) {
    size_t l = utf8_sequence_length(u + i, n - i);
    if (l == 0) {
      memcpy(clean + out, "\xEF\xBF\xBD", 3);
      out += 3;
      i++;
    } else {
      memcpy(clean + out, s + i, l);
      out += l;
      i += l;
    }
  }
  json_t *j = json_stringn(clean, out);
  free(clean);
  return j;
}

static json_t *conv_wide(const wchar_t *w, size_t n)
{
  char *text = malloc(4 * n + 1);
  if (text == NULL)
    return NULL;
  size_t out = 0;
  for (size_t i = 0; i < n; i++) {
    size_t len;
    utf8_encode((uint32_t)w[i], text + out, &len);
    out += len;
  }
  json_t *j = json_stringn(text, out);
  free(text);
  return j;
}

static json_t *conv_real(double v)
{
  return isfinite(v) ? json_real(v) : json_null();
}

static json_t *conv_unsigned(uint64_t v)
{
  if (v <= (uint64_t)INT64_MAX)
    return json_integer((json_int_t)v);
  return json_real((double)v);
}

/* The value of one primitive type at p, copied out byte-wise (no misaligned or
 * mistyped pointer is made). */
#define LOADER(name, type)                                                                 \
  static type name(const unsigned char *p)                                                 \
  {                                                                                        \
    type v;                                                                                \
    memcpy(&v, p, sizeof v);                                                               \
    return v;                                                                              \
  }
LOADER(load_u8, uint8_t)
LOADER(load_i8, int8_t)
LOADER(load_u16, uint16_t)
LOADER(load_i16, int16_t)
LOADER(load_u32, uint32_t)
LOADER(load_i32, int32_t)
LOADER(load_u64, uint64_t)
LOADER(load_i64, int64_t)
LOADER(load_f32, float)
LOADER(load_f64, double)
#undef LOADER

/* Read an integer-like value (for discriminators, enums, bitmasks) of a node. */
static bool read_integer(const dyn_node *t, const unsigned char *p, int64_t *value)
{
  switch (t->kind) {
  case DYN_BOOLEAN: case DYN_BYTE: case DYN_UINT8: *value = load_u8(p); return true;
  case DYN_INT8: case DYN_CHAR8: *value = load_i8(p); return true;
  case DYN_INT16: *value = load_i16(p); return true;
  case DYN_UINT16: case DYN_CHAR16: *value = load_u16(p); return true;
  case DYN_INT32: case DYN_ENUM: *value = load_i32(p); return true;
  case DYN_UINT32: *value = load_u32(p); return true;
  case DYN_INT64: case DYN_UINT64: *value = load_i64(p); return true;
  case DYN_BITMASK: {
    const uint64_t v = t->size == 1   ? load_u8(p)
                       : t->size == 2 ? load_u16(p)
                       : t->size == 4 ? load_u32(p)
                                      : load_u64(p);
    *value = (int64_t)v;
    return true;
  }
  default:
    return false;
  }
}

static json_t *conv_value(converter *c, const dyn_node *t, const unsigned char *p,
                          bool keys_only);

static bool conv_set(converter *c, json_t *object, const char *name, json_t *value)
{
  if (value == NULL || json_object_set_new(object, name, value) != 0) {
    c->out_of_memory = true;
    return false;
  }
  return true;
}

static bool conv_append(converter *c, json_t *array, json_t *value)
{
  if (value == NULL || json_array_append_new(array, value) != 0) {
    c->out_of_memory = true;
    return false;
  }
  return true;
}

/* Does struct t (or a base of it) mark key members? */
static bool struct_has_keys(const dyn_node *t)
{
  for (int depth = 0; t != NULL && depth < MAX_NESTING; depth++, t = t->base)
    if (t->has_key_members)
      return true;
  return false;
}

/* Members of struct t (base first) into object; with only_keys, just the members marked
 * @key. keys_only is passed down: a key member of struct type whose struct marks no keys
 * is a key as a whole. */
static bool conv_struct_members(converter *c, const dyn_node *t, const unsigned char *p,
                                bool keys_only, bool only_keys, json_t *object)
{
  if (t->base != NULL && !conv_struct_members(c, t->base, p, keys_only, only_keys, object))
    return false;
  for (uint32_t i = 0; i < t->n_members; i++) {
    const dyn_member *m = &t->members[i];
    if (only_keys && !m->is_key)
      continue;
    size_t len = conv_path_push_name(c, m->name);
    const unsigned char *mp = p + m->offset;
    json_t *value;
    const dyn_node *mt = m->type;
    while (mt->kind == DYN_ALIAS)
      mt = mt->element;
    if ((m->is_optional || m->is_external) && !(mt->kind == DYN_STRING && mt->bound == 0) &&
        !(mt->kind == DYN_WSTRING && mt->bound == 0)) {
      const unsigned char *target;
      memcpy(&target, mp, sizeof target);
      if (target == NULL) {
        if (!m->is_optional)
          conv_problem(c, "external member has no value");
        value = json_null();
      } else {
        value = conv_value(c, mt, target, keys_only);
      }
    } else {
      value = conv_value(c, mt, mp, keys_only);
    }
    c->path[len] = '\0';
    if (!conv_set(c, object, m->name, value))
      return false;
  }
  return true;
}

static const char *enum_literal(const dyn_node *t, int64_t value)
{
  for (uint32_t i = 0; i < t->n_literals; i++)
    if (t->literals[i].value == value)
      return t->literals[i].name;
  return NULL;
}

static json_t *conv_array_dims(converter *c, const dyn_node *t, const unsigned char *p,
                               uint32_t dim, uint32_t *index, bool keys_only)
{
  json_t *array = json_array();
  if (array == NULL)
    return NULL;
  for (uint32_t i = 0; i < t->dims[dim]; i++) {
    json_t *value;
    if (dim + 1 < t->n_dims) {
      value = conv_array_dims(c, t, p, dim + 1, index, keys_only);
    } else {
      size_t len = conv_path_push_index(c, *index);
      value = conv_value(c, t->element, p + (size_t)*index * t->element->size, keys_only);
      c->path[len] = '\0';
      (*index)++;
    }
    if (!conv_append(c, array, value)) {
      json_decref(array);
      return NULL;
    }
  }
  return array;
}

static json_t *conv_value(converter *c, const dyn_node *t, const unsigned char *p,
                          bool keys_only)
{
  if (c->out_of_memory)
    return NULL;
  if (c->depth >= MAX_NESTING) {
    conv_problem(c, "nesting deeper than %d levels", MAX_NESTING);
    return json_null();
  }
  c->depth++;
  json_t *result = NULL;
  switch (t->kind) {
  case DYN_BOOLEAN:
    result = json_boolean(load_u8(p) != 0);
    break;
  case DYN_BYTE: case DYN_UINT8: case DYN_INT8: case DYN_INT16: case DYN_UINT16:
  case DYN_INT32: case DYN_UINT32: case DYN_INT64: {
    int64_t v = 0;
    read_integer(t, p, &v);
    result = json_integer((json_int_t)v);
    break;
  }
  case DYN_UINT64:
    result = conv_unsigned(load_u64(p));
    break;
  case DYN_CHAR8:
  case DYN_CHAR16: {
    /* CHAR8 is Latin-1: its code is the code point */
    const uint32_t code = t->kind == DYN_CHAR8 ? load_u8(p) : load_u16(p);
    char text[4];
    size_t len;
    utf8_encode(code, text, &len);
    result = json_stringn(text, len);
    break;
  }
  case DYN_FLOAT32:
    result = conv_real((double)load_f32(p));
    break;
  case DYN_FLOAT64:
    result = conv_real(load_f64(p));
    break;
  case DYN_STRING:
    if (t->bound == 0) {
      const char *s;
      memcpy(&s, p, sizeof s);
      result = s != NULL ? conv_bytes(c, s, strlen(s)) : json_null();
    } else {
      const char *s = (const char *)p;
      size_t n = 0;
      while (n <= t->bound && s[n] != '\0')
        n++;
      if (n > t->bound) {
        conv_problem(c, "bounded string not terminated");
        n = t->bound;
      }
      result = conv_bytes(c, s, n);
    }
    break;
  case DYN_WSTRING:
    if (t->bound == 0) {
      const wchar_t *w;
      memcpy(&w, p, sizeof w);
      result = w != NULL ? conv_wide(w, wcslen(w)) : json_null();
    } else {
      const wchar_t *w = (const wchar_t *)(const void *)p;
      size_t n = 0;
      while (n < t->bound && w[n] != 0)
        n++;
      result = conv_wide(w, n);
    }
    break;
  case DYN_ENUM: {
    int64_t v = 0;
    read_integer(t, p, &v);
    const char *name = enum_literal(t, v);
    result = name != NULL ? json_string(name) : json_integer((json_int_t)v);
    break;
  }
  case DYN_BITMASK: {
    int64_t raw = 0;
    read_integer(t, p, &raw);
    uint64_t bits = (uint64_t)raw;
    result = json_array();
    for (uint32_t i = 0; result != NULL && i < t->n_literals; i++) {
      int64_t position = t->literals[i].value;
      if (position >= 0 && position < 64 && (bits & (UINT64_C(1) << position))) {
        bits &= ~(UINT64_C(1) << position);
        if (!conv_append(c, result, json_string(t->literals[i].name))) {
          json_decref(result);
          result = NULL;
        }
      }
    }
    if (result != NULL && bits != 0 && !conv_append(c, result, conv_unsigned(bits))) {
      json_decref(result);
      result = NULL;
    }
    break;
  }
  case DYN_SEQUENCE: {
    dds_sequence_t seq;
    memcpy(&seq, p, sizeof seq);
    if (seq._length > 0 && seq._buffer == NULL) {
      conv_problem(c, "sequence of length %u has no buffer", (unsigned)seq._length);
      result = json_null();
      break;
    }
    if (seq._length > seq._maximum && seq._maximum != 0) {
      conv_problem(c, "sequence length %u exceeds its buffer (%u)", (unsigned)seq._length,
                   (unsigned)seq._maximum);
      result = json_null();
      break;
    }
    result = json_array();
    for (uint32_t i = 0; result != NULL && i < seq._length; i++) {
      size_t len = conv_path_push_index(c, i);
      json_t *value =
          conv_value(c, t->element, seq._buffer + (size_t)i * t->element->size, keys_only);
      c->path[len] = '\0';
      if (!conv_append(c, result, value)) {
        json_decref(result);
        result = NULL;
      }
    }
    break;
  }
  case DYN_ARRAY: {
    uint32_t index = 0;
    result = conv_array_dims(c, t, p, 0, &index, keys_only);
    break;
  }
  case DYN_ALIAS:
    c->depth--;
    return conv_value(c, t->element, p, keys_only);
  case DYN_STRUCT:
    result = json_object();
    if (result != NULL &&
        !conv_struct_members(c, t, p, keys_only, keys_only && struct_has_keys(t), result)) {
      json_decref(result);
      result = NULL;
    }
    break;
  case DYN_UNION: {
    const dyn_node *d = t->discriminator;
    while (d->kind == DYN_ALIAS)
      d = d->element;
    int64_t disc = 0;
    read_integer(d, p, &disc);
    result = json_object();
    if (result == NULL || !conv_set(c, result, "discriminator", conv_value(c, d, p, false))) {
      json_decref(result);
      result = NULL;
      break;
    }
    const dyn_case *selected = NULL, *fallback = NULL;
    for (uint32_t i = 0; selected == NULL && i < t->n_cases; i++) {
      if (t->cases[i].is_default)
        fallback = &t->cases[i];
      for (uint32_t l = 0; l < t->cases[i].n_labels; l++)
        if ((int64_t)t->cases[i].labels[l] == disc)
          selected = &t->cases[i];
    }
    if (selected == NULL)
      selected = fallback;
    if (selected != NULL && !keys_only) {
      const unsigned char *mp = p + t->member_offset;
      size_t len = conv_path_push_name(c, selected->name);
      json_t *value;
      if (selected->is_external) {
        const unsigned char *target;
        memcpy(&target, mp, sizeof target);
        value = target != NULL ? conv_value(c, selected->type, target, false) : json_null();
      } else {
        value = conv_value(c, selected->type, mp, false);
      }
      c->path[len] = '\0';
      if (!conv_set(c, result, selected->name, value)) {
        json_decref(result);
        result = NULL;
      }
    }
    break;
  }
  }
  c->depth--;
  if (result == NULL)
    c->out_of_memory = true;
  return result;
}

json_t *shipsim_dynamic_type_to_json(const shipsim_dynamic_type *type, const void *sample,
                                     bool keys_only, char *problem, size_t problem_size)
{
  converter c;
  memset(&c, 0, sizeof c);
  c.problem = problem;
  c.problem_size = problem_size;
  if (problem != NULL && problem_size > 0)
    problem[0] = '\0';
  if (type == NULL || sample == NULL) {
    conv_problem(&c, "no sample");
    return json_null();
  }
  /* the key of a keyless topic is empty (its invalid samples carry no data at all) */
  if (keys_only && type->root->kind == DYN_STRUCT && !struct_has_keys(type->root))
    return json_object();
  json_t *j = conv_value(&c, type->root, sample, keys_only);
  if (c.out_of_memory) {
    json_decref(j);
    return NULL;
  }
  return j;
}

/* ---- describe ----------------------------------------------------------------------- */

static const char *kind_name(dyn_kind kind)
{
  switch (kind) {
  case DYN_BOOLEAN: return "boolean";
  case DYN_BYTE: return "octet";
  case DYN_INT8: return "int8";
  case DYN_UINT8: return "uint8";
  case DYN_CHAR8: return "char";
  case DYN_INT16: return "short";
  case DYN_UINT16: return "unsigned short";
  case DYN_CHAR16: return "wchar";
  case DYN_INT32: return "long";
  case DYN_UINT32: return "unsigned long";
  case DYN_INT64: return "long long";
  case DYN_UINT64: return "unsigned long long";
  case DYN_FLOAT32: return "float";
  case DYN_FLOAT64: return "double";
  case DYN_STRING: return "string";
  case DYN_WSTRING: return "wstring";
  case DYN_ENUM: return "enum";
  case DYN_BITMASK: return "bitmask";
  case DYN_SEQUENCE: return "sequence";
  case DYN_ARRAY: return "array";
  case DYN_ALIAS: return "alias";
  case DYN_STRUCT: return "struct";
  case DYN_UNION: return "union";
  }
  return "?";
}

static const char *extensibility_name(uint16_t e)
{
  if (e == DDS_XTypes_IS_MUTABLE)
    return "mutable";
  return e == DDS_XTypes_IS_APPENDABLE ? "appendable" : "final";
}

typedef struct describer {
  const dyn_node *stack[MAX_NESTING + 1];
  int depth;
} describer;

static json_t *describe_node(describer *d, const dyn_node *t)
{
  json_t *j = json_object();
  if (j == NULL)
    return NULL;
  json_object_set_new(j, "kind", json_string(kind_name(t->kind)));
  if (t->name != NULL)
    json_object_set_new(j, "name", json_string(t->name));
  for (int i = 0; i < d->depth; i++) {
    if (d->stack[i] == t) { /* recursion: name only */
      json_object_set_new(j, "recursive", json_true());
      return j;
    }
  }
  if (d->depth >= MAX_NESTING)
    return j;
  d->stack[d->depth++] = t;
  switch (t->kind) {
  case DYN_STRING: case DYN_WSTRING:
    if (t->bound > 0)
      json_object_set_new(j, "bound", json_integer(t->bound));
    break;
  case DYN_ENUM: case DYN_BITMASK: {
    json_t *literals = json_array();
    for (uint32_t i = 0; literals != NULL && i < t->n_literals; i++) {
      json_t *l = json_object();
      json_object_set_new(l, "name", json_string(t->literals[i].name));
      json_object_set_new(l, t->kind == DYN_ENUM ? "value" : "position",
                          json_integer((json_int_t)t->literals[i].value));
      json_array_append_new(literals, l);
    }
    json_object_set_new(j, t->kind == DYN_ENUM ? "literals" : "flags", literals);
    json_object_set_new(j, "bit_bound", json_integer(t->bit_bound));
    break;
  }
  case DYN_SEQUENCE:
    if (t->bound > 0)
      json_object_set_new(j, "bound", json_integer(t->bound));
    json_object_set_new(j, "element", describe_node(d, t->element));
    break;
  case DYN_ARRAY: {
    json_t *dims = json_array();
    for (uint32_t i = 0; dims != NULL && i < t->n_dims; i++)
      json_array_append_new(dims, json_integer(t->dims[i]));
    json_object_set_new(j, "dimensions", dims);
    json_object_set_new(j, "element", describe_node(d, t->element));
    break;
  }
  case DYN_ALIAS:
    json_object_set_new(j, "type", describe_node(d, t->element));
    break;
  case DYN_STRUCT: {
    json_object_set_new(j, "extensibility", json_string(extensibility_name(t->extensibility)));
    if (t->base != NULL)
      json_object_set_new(j, "base", describe_node(d, t->base));
    json_t *members = json_array();
    for (uint32_t i = 0; members != NULL && i < t->n_members; i++) {
      const dyn_member *m = &t->members[i];
      json_t *jm = json_object();
      json_object_set_new(jm, "name", json_string(m->name));
      if (m->is_key)
        json_object_set_new(jm, "key", json_true());
      if (m->is_optional)
        json_object_set_new(jm, "optional", json_true());
      if (m->is_external)
        json_object_set_new(jm, "external", json_true());
      json_object_set_new(jm, "type", describe_node(d, m->type));
      json_array_append_new(members, jm);
    }
    json_object_set_new(j, "members", members);
    break;
  }
  case DYN_UNION: {
    json_object_set_new(j, "extensibility", json_string(extensibility_name(t->extensibility)));
    json_object_set_new(j, "discriminator", describe_node(d, t->discriminator));
    json_t *cases = json_array();
    for (uint32_t i = 0; cases != NULL && i < t->n_cases; i++) {
      const dyn_case *uc = &t->cases[i];
      json_t *jc = json_object();
      json_object_set_new(jc, "name", json_string(uc->name));
      json_t *labels = json_array();
      for (uint32_t l = 0; labels != NULL && l < uc->n_labels; l++)
        json_array_append_new(labels, json_integer(uc->labels[l]));
      json_object_set_new(jc, "labels", labels);
      if (uc->is_default)
        json_object_set_new(jc, "default", json_true());
      json_object_set_new(jc, "type", describe_node(d, uc->type));
      json_array_append_new(cases, jc);
    }
    json_object_set_new(j, "cases", cases);
    break;
  }
  default:
    break;
  }
  d->depth--;
  return j;
}

json_t *shipsim_dynamic_type_describe(const shipsim_dynamic_type *type)
{
  describer d;
  memset(&d, 0, sizeof d);
  return describe_node(&d, type->root);
}

/* ---- JSON path ---------------------------------------------------------------------- */

json_t *shipsim_json_path(json_t *root, const char *path)
{
  if (root == NULL || path == NULL)
    return NULL;
  json_t *current = root;
  const char *s = path;
  bool need_name = false; /* just after a '.' */
  while (*s != '\0') {
    if (*s == '[') {
      if (need_name)
        return NULL;
      s++;
      char *end = NULL;
      if (!(*s == '-' || (*s >= '0' && *s <= '9')))
        return NULL;
      long long index = strtoll(s, &end, 10);
      if (end == s || *end != ']' || !json_is_array(current))
        return NULL;
      s = end + 1;
      long long size = (long long)json_array_size(current);
      if (index < 0)
        index += size;
      if (index < 0 || index >= size)
        return NULL;
      current = json_array_get(current, (size_t)index);
    } else if (*s == '.') {
      if (need_name || s == path)
        return NULL;
      need_name = true;
      s++;
    } else {
      if (s != path && !need_name)
        return NULL; /* e.g. "a[0]b" */
      size_t n = strcspn(s, ".[]");
      if (n == 0 || !json_is_object(current))
        return NULL;
      char name[257];
      if (n >= sizeof name)
        return NULL;
      memcpy(name, s, n);
      name[n] = '\0';
      current = json_object_get(current, name);
      if (current == NULL)
        return NULL;
      s += n;
      need_name = false;
    }
  }
  return need_name ? NULL : current;
}

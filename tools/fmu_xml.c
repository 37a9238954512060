/* The modelDescription.xml of a fall's FMU (FMI 2.0, co-simulation), written from the same
 * variable list as the FMU's binary uses (fmu/sim.h). */
#include "fmu_pack.h"

#include <stdio.h>
#include <string.h>

/* s with the five XML specials escaped */
static void put_escaped(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default: fputc(*s, f);
        }
    }
}

static void put_units(FILE *f)
{
    static const char *const base[4] = {"kg", "m", "s", "rad"};
    const tnf_unit *u;
    int k;
    fputs("  <UnitDefinitions>\n", f);
    for (u = tnf_units; u->name; u++) {
        int e[4];
        e[0] = u->kg, e[1] = u->m, e[2] = u->s, e[3] = u->rad;
        fprintf(f, "    <Unit name=\"%s\"><BaseUnit", u->name);
        for (k = 0; k < 4; k++)
            if (e[k])
                fprintf(f, " %s=\"%d\"", base[k], e[k]);
        fputs("/></Unit>\n", f);
    }
    fputs("  </UnitDefinitions>\n", f);
}

static void put_variable(FILE *f, const tnf_var *v, int vr)
{
    static const char *const causality[3] = {"output", "input", "parameter"};
    fprintf(f, "    <ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"", v->name, vr);
    put_escaped(f, v->description);
    fprintf(f, "\" causality=\"%s\" variability=\"%s\"", causality[v->causality],
            v->causality != TNF_PARAMETER ? "continuous" : v->tunable ? "tunable" : "fixed");
    if (v->causality == TNF_OUTPUT)
        fprintf(f, ">\n      <Real unit=\"%s\"/>\n", v->unit);
    else
        fprintf(f, ">\n      <Real unit=\"%s\" start=\"%.17g\"/>\n", v->unit, *v->slot);
    fputs("    </ScalarVariable>\n", f);
}

int tnt_fmu_description(const tnf_sim *x, const char *id, const char *scenario, FILE *f)
{
    char guid[64];
    int i;
    tnf_sim_guid(x, guid, sizeof guid);
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\" "
          "modelName=\"", f);
    put_escaped(f, id);
    fprintf(f, "\" guid=\"%s\"\n  description=\"a fall simulated by tentou: ", guid);
    put_escaped(f, scenario);
    fprintf(f, "\"\n  generationTool=\"tentou %s\" variableNamingConvention=\"structured\" "
            "numberOfEventIndicators=\"0\">\n", TN_VERSION_STRING);
    fprintf(f, "  <CoSimulation modelIdentifier=\"%s\" canHandleVariableCommunicationStepSize="
            "\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" "
            "canNotUseMemoryManagementFunctions=\"true\"/>\n", id);
    put_units(f);
    fputs("  <LogCategories>\n    <Category name=\"logStatusError\"/>\n"
          "    <Category name=\"logAll\"/>\n  </LogCategories>\n", f);
    fprintf(f, "  <DefaultExperiment startTime=\"0\" stopTime=\"%.17g\" stepSize=\"%.17g\"/>\n",
            x->sc.duration, x->sc.record_rate > 0 ? 1.0 / x->sc.record_rate : 0.01);
    fputs("  <ModelVariables>\n", f);
    for (i = 0; i < x->nvar; i++)
        put_variable(f, &x->var[i], i);
    fputs("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n", f);
    for (i = 0; i < x->nvar; i++)
        if (x->var[i].causality == TNF_OUTPUT)
            fprintf(f, "      <Unknown index=\"%d\"/>\n", i + 1);
    fputs("    </Outputs>\n    <InitialUnknowns>\n", f);
    for (i = 0; i < x->nvar; i++)
        if (x->var[i].causality == TNF_OUTPUT)
            fprintf(f, "      <Unknown index=\"%d\"/>\n", i + 1);
    fputs("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n", f);
    return ferror(f) ? -1 : 0;
}

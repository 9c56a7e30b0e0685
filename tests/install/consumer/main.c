#include <sandwater/sandwater.h>
#include <stdio.h>

/* Links against the installed library, creates a world, adds sand, steps once. */
int main(void) {
    if (swGetVersion() != SW_VERSION) {
        printf("header %d, library %u\n", SW_VERSION, swGetVersion());
        return 1;
    }
    swWorldDef def = swDefaultWorldDef();
    def.domainMax = (swVec3){0.2f, 0.2f, 0.2f};
    swWorldId world;
    if (swCreateWorld(&def, &world) != SW_OK) return 1;
    swBoxDef box = swDefaultBoxDef();
    uint32_t added = 0;
    if (swWorld_AddSandBox(world, &box, &added) != SW_OK || added != 125) return 1;
    if (swWorld_Step(world, 0.001f, 0) != SW_OK) return 1;
    swDestroyWorld(world);
    printf("consumer: ok, %u grains\n", added);
    return 0;
}

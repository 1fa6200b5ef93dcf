/* commands.h -- one function per `frenetkit` command; each returns its exit
 * status (args.h). argv[0] is the command's name. */
#ifndef CLI_COMMANDS_H
#define CLI_COMMANDS_H

int cmd_list(int argc, char **argv);
int cmd_analyze(int argc, char **argv);
int cmd_rotation_curve(int argc, char **argv);
int cmd_surface(int argc, char **argv);
int cmd_euler(int argc, char **argv);
int cmd_quat(int argc, char **argv);
int cmd_verify(int argc, char **argv);
int cmd_track(int argc, char **argv);
int cmd_geodesic(int argc, char **argv);
int cmd_rhumb(int argc, char **argv);
int cmd_aircraft(int argc, char **argv);
int cmd_render(int argc, char **argv);

#endif

/* message.h -- the one line on stderr that every refusal prints,
 * "frenetkit CMD: what is wrong", shared by the command line and the text
 * I/O it calls (which never print anything else to stderr). */
#ifndef IO_MESSAGE_H
#define IO_MESSAGE_H

/* The running command's name for messages, e.g. "analyze" ("" at first). */
void message_command(const char *name);
/* A function called before each message (the progress line erases itself,
 * so the message gets a line of its own); NULL for none. */
void message_hook(void (*before)(void));
/* Print "frenetkit CMD: <message>\n" to stderr (printf's format). */
void message_error(const char *fmt, ...);

#endif
